#include "linalg/LinearSolver.hpp"

#include "linalg/BiCgStabSolver.hpp"
#include "linalg/CholmodSolver.hpp"
#include "linalg/ConjugateGradientSolver.hpp"

namespace dfdrl {

const LinearSolverRegistry& linearSolvers() {
    static const LinearSolverRegistry registry = [] {
        LinearSolverRegistry r("linear solver");
        r.add("cholmod", [](const LinearSolverSettings& s) { return std::make_unique<CholmodSolver>(s); });
        r.add("conjugateGradient",
              [](const LinearSolverSettings& s) { return std::make_unique<ConjugateGradientSolver>(s); });
        r.add("biCGStab", [](const LinearSolverSettings& s) { return std::make_unique<BiCgStabSolver>(s); });
        return r;
    }();
    return registry;
}

} // namespace dfdrl
