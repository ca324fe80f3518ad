#pragma once
// Jacobi-preconditioned BiCGStab (Eigen) for the non-symmetric momentum matrix of semi-implicit
// convection (solvers/IncompressibleFlow.hpp), which changes every step: setMatrix() is cheap (the
// inverse diagonal), and the mass term V/Δt keeps the matrix diagonally dominant at the Courant
// numbers a run uses, so a few iterations from the previous step's velocity converge.
#include <Eigen/IterativeLinearSolvers>

#include "linalg/LinearSolver.hpp"

namespace dfdrl {

class BiCgStabSolver : public LinearSolver {
public:
    explicit BiCgStabSolver(const LinearSolverSettings& settings);
    void setMatrix(const SparseMatrix& A) override;
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) override;
    std::string description() const override;
    bool acceptsNonSymmetric() const override { return true; }

private:
    LinearSolverSettings settings_;
    SparseMatrix A_;
    Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> bicg_;

};

} // namespace dfdrl
