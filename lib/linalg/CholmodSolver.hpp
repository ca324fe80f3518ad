#pragma once
// Sparse Cholesky (simplicial LDL^T) with SuiteSparse CHOLMOD: a fill-reducing ordering and
// numeric factorisation in setMatrix(), then two triangular solves per call.  The solve
// streams the factor once for all right-hand sides, so solving u and v together costs little
// more than one.
//
// The factor of a strongly diagonally dominant matrix (the momentum operator V/Δt + ν/2 (−∇²))
// decays fast away from the diagonal: on gridII more than half of its entries are below 1e-16
// once scaled, |L_ij| √(D_j / D_i).  Entries below `dropTolerance` are dropped, and when that
// leaves less than 60 % of the factor, the solves run on this project's copy of the rest (rows
// for the forward, columns for the backward substitution, every unknown written once) instead
// of CHOLMOD's.  With the default 1e-16 the solution is the same to round-off and the momentum
// solve takes half the time; the factor of a Laplacian (the pressure) does not decay and keeps
// CHOLMOD's solve.
#include "linalg/LinearSolver.hpp"

namespace dfdrl {

class CholmodSolver : public LinearSolver {
public:
    explicit CholmodSolver(const LinearSolverSettings& settings);
    ~CholmodSolver() override;
    CholmodSolver(const CholmodSolver&) = delete;
    CholmodSolver& operator=(const CholmodSolver&) = delete;

    void setMatrix(const SparseMatrix& A) override;
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) override;
    std::string description() const override;

    long factorNonZeros() const;
    /// The share of the factor's entries the solves use (1 unless entries were dropped).
    double keptShare() const;

private:
    // Drops the small entries of the factor and switches to the own solve if that pays off.
    void truncateFactor();

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace dfdrl
