#include "linalg/ConjugateGradientSolver.hpp"

#include "core/Error.hpp"

namespace dfdrl {

ConjugateGradientSolver::ConjugateGradientSolver(const LinearSolverSettings& settings) : settings_(settings) {
    cg_.setTolerance(settings.tolerance);
    cg_.setMaxIterations(settings.maxIterations);
}

void ConjugateGradientSolver::setMatrix(const SparseMatrix& A) {
    A_ = A;
    cg_.compute(A_);
    if (cg_.info() != Eigen::Success)
        throw Error("conjugateGradient: preconditioner construction failed");
}

void ConjugateGradientSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                    Eigen::Ref<Eigen::MatrixXd> X) {
    int most = 0;
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
        // warm start from the previous solution held in X
        const Eigen::VectorXd guess = X.col(j);
        X.col(j) = cg_.solveWithGuess(B.col(j), guess);
        if (cg_.info() != Eigen::Success)
            throw Error(
                fmt::format("conjugateGradient: no convergence to {:g} in {} iterations (residual {:g})",
                            settings_.tolerance, settings_.maxIterations, cg_.error()));
        most = std::max(most, static_cast<int>(cg_.iterations()));
    }
    iterations_.add(most);
}

std::string ConjugateGradientSolver::description() const {
    return fmt::format("conjugateGradient (incomplete Cholesky, tolerance {:g})", settings_.tolerance);
}

} // namespace dfdrl
