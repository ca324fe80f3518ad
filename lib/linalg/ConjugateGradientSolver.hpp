#pragma once
// Preconditioned conjugate gradients (Eigen, incomplete-Cholesky preconditioner): a reference
// for the direct solver and the fallback for meshes too large to factorise.
#include <Eigen/IterativeLinearSolvers>

#include "linalg/LinearSolver.hpp"

namespace dfdrl {

class ConjugateGradientSolver : public LinearSolver {
public:
    explicit ConjugateGradientSolver(const LinearSolverSettings& settings);
    void setMatrix(const SparseMatrix& A) override;
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) override;
    std::string description() const override;
    const IterationCount* iterations() const override { return &iterations_; }

private:
    LinearSolverSettings settings_;
    SparseMatrix A_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>
        cg_;
    IterationCount iterations_;
};

} // namespace dfdrl
