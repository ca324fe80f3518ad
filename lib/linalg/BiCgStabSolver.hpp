#pragma once
// Jacobi-preconditioned BiCGStab for the non-symmetric momentum matrix of semi-implicit convection
// (solvers/IncompressibleFlow.hpp), which changes every step: setMatrix() is cheap (new values on a
// kept pattern, and the inverse diagonal), and the mass term V/Δt keeps the matrix diagonally
// dominant at the Courant numbers a run uses, so a few iterations from the previous step's velocity
// converge.
//
// The velocity components share one matrix, so their iterations run together, each with its own
// scalars: one pass over the matrix serves all of them, and each iteration's vector updates and dot
// products are fused into five passes over the rows (a matrix in rows, the columns of X
// interleaved).  A component whose residual is small enough stops changing while the others go on.
#include <vector>

#include "linalg/LinearSolver.hpp"

namespace dfdrl {

class BiCgStabSolver : public LinearSolver {
public:
    explicit BiCgStabSolver(const LinearSolverSettings& settings);
    void setMatrix(const SparseMatrix& A) override;
    /// Iterates from the guess in X until every column's residual is below `tolerance` times its
    /// residual at the guess (as OpenFOAM's relTol).
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) override;
    std::string description() const override;
    bool acceptsNonSymmetric() const override { return true; }
    const IterationCount* iterations() const override { return &iterations_; }

    /// How many right-hand sides one pass serves (X's columns are taken in groups of at most this).
    static constexpr int maxColumnsPerPass = 3;

private:
    /// Returns the iterations it took.
    template <int M>
    int solveColumns(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X,
                     Eigen::Index first);

    LinearSolverSettings settings_;
    // A by rows: the solver reads a row's entries together (no scatter), from a column-major input.
    std::vector<int> rowStart_, columns_, fromInput_; // fromInput_[k]: the input's value index of entry k
    std::vector<int> diagonal_;                       // the entry of each row's diagonal (-1: none)
    std::vector<int> inputOuter_, inputInner_;        // the input's pattern, to recognise it next time
    std::vector<double> values_, inverseDiagonal_;
    std::vector<double> work_; // the iteration's vectors, interleaved
    IterationCount iterations_;
};

} // namespace dfdrl
