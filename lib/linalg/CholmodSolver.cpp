#include "linalg/CholmodSolver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <cholmod.h>

#include "core/Error.hpp"

namespace dfdrl {

namespace {

// The kept entries of a factor L D Lᵀ = P A Pᵀ (L unit lower triangular), stored twice: by rows
// for the forward substitution and by columns for the backward one, so that each substitution
// gathers into one unknown at a time.
struct TruncatedFactor {
    std::vector<int> perm; // row i of P A Pᵀ is row perm[i] of A
    std::vector<double> inverseD;
    std::vector<int> rowStart, rowColumn;
    std::vector<double> rowValue;
    std::vector<int> columnStart, columnRow;
    std::vector<double> columnValue;
};

// Solves A x_k = b_k for K right-hand sides together (interleaved in y).
template <int K>
void solveTruncated(const TruncatedFactor& t, const double* const* b, double* const* x,
                    std::vector<double>& y) {
    const int n = static_cast<int>(t.inverseD.size());
    y.resize(static_cast<std::size_t>(K) * n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < K; ++k)
            y[K * i + k] = b[k][t.perm[i]];
    for (int i = 0; i < n; ++i) { // L z = P b
        double sum[K];
        for (int k = 0; k < K; ++k)
            sum[k] = y[K * i + k];
        for (int q = t.rowStart[i]; q < t.rowStart[i + 1]; ++q) {
            const int j = t.rowColumn[q];
            for (int k = 0; k < K; ++k)
                sum[k] -= t.rowValue[q] * y[K * j + k];
        }
        for (int k = 0; k < K; ++k)
            y[K * i + k] = sum[k];
    }
    for (int j = n - 1; j >= 0; --j) { // Lᵀ (P x) = D⁻¹ z
        double sum[K];
        for (int k = 0; k < K; ++k)
            sum[k] = y[K * j + k] * t.inverseD[j];
        for (int q = t.columnStart[j]; q < t.columnStart[j + 1]; ++q) {
            const int i = t.columnRow[q];
            for (int k = 0; k < K; ++k)
                sum[k] -= t.columnValue[q] * y[K * i + k];
        }
        for (int k = 0; k < K; ++k)
            y[K * j + k] = sum[k];
    }
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < K; ++k)
            x[k][t.perm[i]] = y[K * i + k];
}

} // namespace

struct CholmodSolver::Impl {
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
    std::unique_ptr<TruncatedFactor> truncated; // set when dropping paid off; factor is then freed
    std::vector<double> work;
    double dropTolerance = 0.0;
    long nnzFactor = 0, nnzKept = 0;
    cholmod_dense* x = nullptr; // solve2 workspaces, reused between calls
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
    std::string ordering;
    long n = 0;

    Impl() { cholmod_start(&common); }
    ~Impl() {
        cholmod_free_dense(&x, &common);
        cholmod_free_dense(&y, &common);
        cholmod_free_dense(&e, &common);
        cholmod_free_factor(&factor, &common);
        cholmod_finish(&common);
    }
};

CholmodSolver::CholmodSolver(const LinearSolverSettings& settings) : impl_(std::make_unique<Impl>()) {
    cholmod_common& c = impl_->common;
    c.supernodal = CHOLMOD_SIMPLICIAL; // 2D factors are too thin for BLAS to pay off
    c.final_ll = false;                // keep LDL^T: no square roots
    c.nmethods = 1;
    impl_->ordering = settings.ordering;
    if (!(settings.dropTolerance >= 0.0))
        throw InputError(
            fmt::format("cholmod: dropTolerance must not be negative (got {:g})", settings.dropTolerance));
    impl_->dropTolerance = settings.dropTolerance;
    if (settings.ordering == "amd")
        c.method[0].ordering = CHOLMOD_AMD;
    else if (settings.ordering == "nesdis")
        c.method[0].ordering = CHOLMOD_NESDIS;
    else if (settings.ordering == "natural")
        c.method[0].ordering = CHOLMOD_NATURAL;
    else
        throw InputError(fmt::format(
            "cholmod: unknown ordering '{}'; valid choices are: amd, natural, nesdis", settings.ordering));
    c.postorder = true;
}

CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::setMatrix(const SparseMatrix& A) {
    Impl& m = *impl_;
    if (A.rows() != A.cols())
        throw Error("cholmod: matrix is not square");
    // CHOLMOD views Eigen's compressed column storage without copying; stype -1 = use the lower triangle.
    SparseMatrix lower = A.triangularView<Eigen::Lower>();
    lower.makeCompressed();
    cholmod_sparse view{};
    view.nrow = view.ncol = static_cast<size_t>(lower.rows());
    view.nzmax = static_cast<size_t>(lower.nonZeros());
    view.p = lower.outerIndexPtr();
    view.i = lower.innerIndexPtr();
    view.x = lower.valuePtr();
    view.stype = -1;
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = true;
    view.packed = true;

    cholmod_free_factor(&m.factor, &m.common);
    m.truncated.reset();
    m.factor = cholmod_analyze(&view, &m.common);
    if (!m.factor)
        throw Error(fmt::format("cholmod: analysis failed (status {})", m.common.status));
    cholmod_factorize(&view, m.factor, &m.common);
    if (m.common.status == CHOLMOD_NOT_POSDEF)
        throw Error(fmt::format("cholmod: the matrix is not positive definite (column {}): is a reference "
                                "value missing, e.g. no fixed-pressure boundary?",
                                static_cast<long>(m.factor->minor)));
    if (m.common.status < CHOLMOD_OK)
        throw Error(fmt::format("cholmod: factorisation failed (status {})", m.common.status));
    // LDL^T does not stop at a (round-off) zero pivot; a tiny reciprocal condition number means singular.
    const double rcond = cholmod_rcond(m.factor, &m.common);
    if (!(rcond > 1e-13))
        throw Error(fmt::format("cholmod: the matrix is singular (reciprocal condition estimate {:g}): is a "
                                "reference value missing, e.g. no fixed-pressure boundary?",
                                rcond));
    m.n = static_cast<long>(A.rows());
    m.nnzFactor = m.nnzKept = factorNonZeros();
    if (m.dropTolerance > 0.0)
        truncateFactor();
}

void CholmodSolver::truncateFactor() {
    Impl& m = *impl_;
    const cholmod_factor* L = m.factor;
    const int n = static_cast<int>(L->n);
    const int* Lp = static_cast<const int*>(L->p);
    const int* Li = static_cast<const int*>(L->i);
    const int* Lnz = static_cast<const int*>(L->nz);
    const double* Lx = static_cast<const double*>(L->x); // D on the diagonal, L below (LDLᵀ)
    auto kept = [&](int j, int q) {
        const int i = Li[q];
        return std::abs(Lx[q]) * std::sqrt(Lx[Lp[j]] / Lx[Lp[i]]) >= m.dropTolerance;
    };
    long nnzKept = n; // the diagonal
    for (int j = 0; j < n; ++j)
        for (int q = Lp[j] + 1; q < Lp[j] + Lnz[j]; ++q)
            nnzKept += kept(j, q);
    if (nnzKept >= 0.6 * m.nnzFactor)
        return; // CHOLMOD's solve is faster on the whole factor than ours on most of it

    auto t = std::make_unique<TruncatedFactor>();
    const int* perm = static_cast<const int*>(L->Perm);
    t->perm.assign(perm, perm + n);
    t->inverseD.resize(n);
    t->columnStart.assign(n + 1, 0);
    t->rowStart.assign(n + 1, 0);
    for (int j = 0; j < n; ++j) {
        t->inverseD[j] = 1.0 / Lx[Lp[j]];
        t->columnStart[j] = static_cast<int>(t->columnRow.size());
        for (int q = Lp[j] + 1; q < Lp[j] + Lnz[j]; ++q)
            if (kept(j, q)) {
                t->columnRow.push_back(Li[q]);
                t->columnValue.push_back(Lx[q]);
                ++t->rowStart[Li[q] + 1];
            }
    }
    t->columnStart[n] = static_cast<int>(t->columnRow.size());
    for (int i = 0; i < n; ++i)
        t->rowStart[i + 1] += t->rowStart[i];
    t->rowColumn.resize(t->columnRow.size());
    t->rowValue.resize(t->columnRow.size());
    std::vector<int> next(t->rowStart.begin(), t->rowStart.end() - 1);
    for (int j = 0; j < n; ++j) // columns in order: each row's entries come out sorted
        for (int q = t->columnStart[j]; q < t->columnStart[j + 1]; ++q) {
            const int slot = next[t->columnRow[q]]++;
            t->rowColumn[slot] = j;
            t->rowValue[slot] = t->columnValue[q];
        }
    m.nnzKept = nnzKept;
    m.truncated = std::move(t);
    cholmod_free_factor(&m.factor, &m.common);
}

void CholmodSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) {
    Impl& m = *impl_;
    if (!m.factor && !m.truncated)
        throw Error("cholmod: solve() called before setMatrix()");
    if (B.rows() != m.n || X.rows() != m.n || X.cols() != B.cols())
        throw Error("cholmod: right-hand side size does not match the matrix");
    if (m.truncated) {
        for (Eigen::Index j = 0; j < B.cols(); j += 2) {
            if (j + 1 < B.cols()) {
                const double* b[2] = {B.col(j).data(), B.col(j + 1).data()};
                double* x[2] = {X.col(j).data(), X.col(j + 1).data()};
                solveTruncated<2>(*m.truncated, b, x, m.work);
            } else {
                const double* b[1] = {B.col(j).data()};
                double* x[1] = {X.col(j).data()};
                solveTruncated<1>(*m.truncated, b, x, m.work);
            }
        }
        return;
    }
    // CHOLMOD needs contiguous columns with a leading dimension; Eigen::Ref guarantees inner stride 1.
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(B.rows());
    b.ncol = static_cast<size_t>(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = static_cast<size_t>(B.outerStride());
    b.x = const_cast<double*>(B.data());
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    // cholmod_solve2 reuses Y only if it is still nr × n with nr = max(4, #rhs), but leaves it
    // shrunk to its last block of columns: restore the shape, or Y is reallocated on every call.
    const size_t nr = std::max<size_t>(4, b.ncol);
    if (m.y && m.y->nzmax >= nr * b.nrow) {
        m.y->nrow = m.y->d = nr;
        m.y->ncol = b.nrow;
    }
    if (!cholmod_solve2(CHOLMOD_A, m.factor, &b, nullptr, &m.x, nullptr, &m.y, &m.e, &m.common))
        throw Error(fmt::format("cholmod: solve failed (status {})", m.common.status));
    const double* xs = static_cast<const double*>(m.x->x);
    for (Eigen::Index j = 0; j < X.cols(); ++j)
        X.col(j) = Eigen::Map<const Eigen::VectorXd>(xs + j * static_cast<Eigen::Index>(m.x->d), m.n);
}

double CholmodSolver::keptShare() const {
    return impl_->nnzFactor > 0 ? static_cast<double>(impl_->nnzKept) / static_cast<double>(impl_->nnzFactor)
                                : 1.0;
}

long CholmodSolver::factorNonZeros() const {
    if (!impl_->factor)
        return impl_->nnzFactor;
    const cholmod_factor* f = impl_->factor;
    const int* colCounts = static_cast<const int*>(f->nz);
    long nnz = 0;
    for (size_t j = 0; j < f->n; ++j)
        nnz += colCounts[j];
    return nnz;
}

std::string CholmodSolver::description() const {
    if (impl_->truncated)
        return fmt::format("cholmod (simplicial LDLt, {} ordering, nnz(L) {}, {:.0f} % kept above {:g})",
                           impl_->ordering, factorNonZeros(), 100.0 * keptShare(), impl_->dropTolerance);
    return fmt::format("cholmod (simplicial LDLt, {} ordering, nnz(L) {})", impl_->ordering,
                       factorNonZeros());
}

} // namespace dfdrl
