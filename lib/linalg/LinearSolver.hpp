#pragma once
// Linear solvers of the flow solver, behind one interface chosen by name in fvSolution.  On a fixed
// mesh and time step the pressure and (explicit convection) velocity matrices are symmetric positive
// definite and constant: setMatrix() does the expensive work (ordering, factorisation) once and solve()
// is called every step.  Semi-implicit convection makes the velocity matrix non-symmetric and new
// every step; only solvers that acceptsNonSymmetric() take it.
#include <algorithm>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/Registry.hpp"

namespace dfdrl {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The iterations an iterative solver took, over all its solves (a call of solve() is one solve,
/// whatever the number of right-hand sides it serves at once).
struct IterationCount {
    long solves = 0;
    long total = 0;
    int most = 0;
    void add(int n) {
        ++solves;
        total += n;
        most = std::max(most, n);
    }
    double mean() const { return solves ? double(total) / double(solves) : 0.0; }
};

class LinearSolver {
public:
    virtual ~LinearSolver() = default;
    /// A must be symmetric positive definite (only its lower triangle may be read) unless
    /// acceptsNonSymmetric().
    virtual void setMatrix(const SparseMatrix& A) = 0;
    /// Solves A X = B for every column of B.
    virtual void solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) = 0;
    virtual std::string description() const = 0;
    virtual bool acceptsNonSymmetric() const { return false; }
    /// Iterative solvers: the iterations of the solves so far (OpenFOAM's "No Iterations"); direct
    /// solvers have none.
    virtual const IterationCount* iterations() const { return nullptr; }
};

struct LinearSolverSettings {
    std::string solver = "cholmod"; // cholmod | conjugateGradient | biCGStab
    std::string ordering = "amd";   // cholmod: amd | nesdis | natural
    double dropTolerance = 1e-16;   // cholmod: scaled factor entries below it are dropped (0: none)
    double tolerance = 1e-10;       // iterative solvers: relative residual
    int maxIterations = 1000;
};

using LinearSolverRegistry = Registry<LinearSolver, const LinearSolverSettings&>;
/// The registry with every solver of this module.
const LinearSolverRegistry& linearSolvers();

} // namespace dfdrl
