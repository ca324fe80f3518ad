#include "linalg/CholmodSolver.hpp"

#include <algorithm>

#include <cholmod.h>

#include "core/Error.hpp"

namespace dfdrl {

struct CholmodSolver::Impl {
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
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
    if (settings.ordering == "amd")
        c.method[0].ordering = CHOLMOD_AMD;
    else if (settings.ordering == "nesdis")
        c.method[0].ordering = CHOLMOD_NESDIS;
    else if (settings.ordering == "natural")
        c.method[0].ordering = CHOLMOD_NATURAL;
    else
        throw InputError(fmt::format("cholmod: unknown ordering '{}'; valid choices are: amd, natural, nesdis",
                                     settings.ordering));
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
}

void CholmodSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) {
    Impl& m = *impl_;
    if (!m.factor)
        throw Error("cholmod: solve() called before setMatrix()");
    if (B.rows() != m.n || X.rows() != m.n || X.cols() != B.cols())
        throw Error("cholmod: right-hand side size does not match the matrix");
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

long CholmodSolver::factorNonZeros() const {
    if (!impl_->factor)
        return 0;
    const cholmod_factor* f = impl_->factor;
    const int* colCounts = static_cast<const int*>(f->nz);
    long nnz = 0;
    for (size_t j = 0; j < f->n; ++j)
        nnz += colCounts[j];
    return nnz;
}

std::string CholmodSolver::description() const {
    return fmt::format("cholmod (simplicial LDLt, {} ordering, nnz(L) {})", impl_->ordering, factorNonZeros());
}

} // namespace dfdrl
