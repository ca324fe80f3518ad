#include "linalg/BiCgStabSolver.hpp"

#include <algorithm>

#include "core/Error.hpp"

namespace dfdrl {

BiCgStabSolver::BiCgStabSolver(const LinearSolverSettings& settings) : settings_(settings) {
    bicg_.setTolerance(settings.tolerance);
    bicg_.setMaxIterations(settings.maxIterations);
}

void BiCgStabSolver::setMatrix(const SparseMatrix& A) {
    if (A_.rows() == A.rows() && A_.nonZeros() == A.nonZeros() && A_.isCompressed() && A.isCompressed() &&
        std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1, A_.outerIndexPtr()) &&
        std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), A_.innerIndexPtr()))
        std::copy(A.valuePtr(), A.valuePtr() + A.nonZeros(), A_.valuePtr()); // the same pattern: new values only
    else
        A_ = A;
    bicg_.compute(A_);
}

void BiCgStabSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) {
    // For the correction from the guess held in X (the previous step's velocity), so that the tolerance is
    // relative to the guess's residual, as OpenFOAM's relTol: relative to B, whose V/Δt u part is
    // far larger than the step's change, it would stop before the change is resolved.
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
        const Eigen::VectorXd residual = B.col(j) - A_ * X.col(j);
        if (residual.squaredNorm() == 0.0)
            continue;
        X.col(j) += bicg_.solve(residual);
        if (bicg_.info() != Eigen::Success)
            throw Error(fmt::format("biCGStab: no convergence to {:g} in {} iterations (residual {:g})",
                                    settings_.tolerance, settings_.maxIterations, bicg_.error()));
    }
}

std::string BiCgStabSolver::description() const {
    return fmt::format("biCGStab (Jacobi, tolerance {:g})", settings_.tolerance);
}

} // namespace dfdrl
