#include "linalg/BiCgStabSolver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/Error.hpp"

namespace dfdrl {

BiCgStabSolver::BiCgStabSolver(const LinearSolverSettings& settings) : settings_(settings) {}

void BiCgStabSolver::setMatrix(const SparseMatrix& A) {
    if (A.rows() != A.cols())
        throw Error(fmt::format("biCGStab: the matrix is {} x {}, not square", A.rows(), A.cols()));
    const SparseMatrix* input = &A;
    SparseMatrix compressed;
    if (!A.isCompressed()) {
        compressed = A;
        compressed.makeCompressed();
        input = &compressed;
    }
    const int n = static_cast<int>(input->rows());
    const int nnz = static_cast<int>(input->nonZeros());
    const int* outer = input->outerIndexPtr();
    const int* inner = input->innerIndexPtr();
    const bool samePattern = static_cast<int>(inputOuter_.size()) == n + 1 &&
                             static_cast<int>(inputInner_.size()) == nnz &&
                             std::equal(outer, outer + n + 1, inputOuter_.begin()) &&
                             std::equal(inner, inner + nnz, inputInner_.begin());
    if (!samePattern) { // the transpose of the column pattern, with where each entry comes from
        inputOuter_.assign(outer, outer + n + 1);
        inputInner_.assign(inner, inner + nnz);
        rowStart_.assign(n + 1, 0);
        for (int k = 0; k < nnz; ++k)
            ++rowStart_[inner[k] + 1];
        for (int i = 0; i < n; ++i)
            rowStart_[i + 1] += rowStart_[i];
        std::vector<int> next(rowStart_.begin(), rowStart_.end() - 1);
        columns_.resize(nnz);
        fromInput_.resize(nnz);
        for (int j = 0; j < n; ++j) // columns in order: each row's entries come out sorted
            for (int k = outer[j]; k < outer[j + 1]; ++k) {
                const int slot = next[inner[k]]++;
                columns_[slot] = j;
                fromInput_[slot] = k;
            }
        values_.resize(nnz);
        diagonal_.assign(n, -1);
        for (int i = 0; i < n; ++i)
            for (int k = rowStart_[i]; k < rowStart_[i + 1]; ++k)
                if (columns_[k] == i)
                    diagonal_[i] = k;
        inverseDiagonal_.resize(n);
    }
    const double* inputValues = input->valuePtr();
    for (int k = 0; k < nnz; ++k)
        values_[k] = inputValues[fromInput_[k]];
    for (int i = 0; i < n; ++i) {
        if (diagonal_[i] < 0 || values_[diagonal_[i]] == 0.0)
            throw Error(
                fmt::format("biCGStab: the matrix has no diagonal entry in row {} (Jacobi needs one)", i));
        inverseDiagonal_[i] = 1.0 / values_[diagonal_[i]];
    }
}

void BiCgStabSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X) {
    DFDRL_ASSERT(B.rows() == static_cast<Eigen::Index>(inverseDiagonal_.size()) && X.rows() == B.rows() &&
                 X.cols() == B.cols());
    int most = 0;
    for (Eigen::Index first = 0; first < B.cols(); first += maxColumnsPerPass) {
        switch (std::min<Eigen::Index>(B.cols() - first, maxColumnsPerPass)) {
        case 1:
            most = std::max(most, solveColumns<1>(B, X, first));
            break;
        case 2:
            most = std::max(most, solveColumns<2>(B, X, first));
            break;
        default:
            most = std::max(most, solveColumns<3>(B, X, first));
        }
    }
    iterations_.add(most);
}

// Van der Vorst's BiCGStab, preconditioned on the right by D⁻¹ (so the residual checked is the true one),
// for the columns [first, first + M) of X at once.  A column whose recurrence breaks down (ρ = (r̂, r) or
// ω near zero) restarts with its current residual as r̂.
template <int M>
int BiCgStabSolver::solveColumns(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X,
                                 Eigen::Index first) {
    using Scalars = std::array<double, M>;
    const int n = static_cast<int>(inverseDiagonal_.size());
    const std::size_t size = std::size_t(n) * M;
    work_.resize(8 * size); // t stays finite where a column skips it (ω = 0): growth fills zeros
    double* const x = work_.data();
    double* const r = x + size; // also s, in place
    double* const rHat = r + size;
    double* const p = rHat + size;
    double* const v = p + size;
    double* const y = v + size;
    double* const z = y + size;
    double* const t = z + size;
    const int* const rowStart = rowStart_.data();
    const int* const col = columns_.data();
    const double* const a = values_.data();
    const double* const dInv = inverseDiagonal_.data();
    // Row i of A times the interleaved columns of u: the M values of a neighbour are adjacent, so one
    // vector multiply-add per matrix entry serves them all.
    using Row = Eigen::Array<double, M, 1>;
    const auto rowTimes = [&](int i, const double* u) {
        Row sum = Row::Zero();
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k)
            sum += a[k] * Eigen::Map<const Row>(u + std::size_t(col[k]) * M);
        return sum;
    };

    for (int i = 0; i < n; ++i)
        for (int c = 0; c < M; ++c)
            x[i * M + c] = X(i, first + c);
    Scalars rr{}; // (r, r)
    for (int i = 0; i < n; ++i) {
        const Row ax = rowTimes(i, x);
        for (int c = 0; c < M; ++c) {
            const double residual = B(i, first + c) - ax[c];
            r[i * M + c] = rHat[i * M + c] = residual;
            p[i * M + c] = v[i * M + c] = 0.0;
            rr[c] += residual * residual;
        }
    }
    const double tol2 = settings_.tolerance * settings_.tolerance;
    constexpr double eps2 = std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
    const Scalars initial = rr;
    Scalars threshold, rHatNorm2 = rr, rho = rr, rhoOld, alpha, omega;
    std::array<bool, M> active, restart{};
    for (int c = 0; c < M; ++c) {
        threshold[c] = tol2 * rr[c];
        active[c] = rr[c] > 0.0;
        rhoOld[c] = alpha[c] = omega[c] = 1.0;
    }
    int iterations = 0;
    while (std::any_of(active.begin(), active.end(), [](bool b) { return b; })) {
        if (iterations == settings_.maxIterations) {
            double worst = 0.0;
            for (int c = 0; c < M; ++c)
                if (active[c])
                    worst = std::max(worst, std::sqrt(rr[c] / initial[c]));
            throw Error(
                fmt::format("biCGStab: no convergence to {:g} in {} iterations (relative residual {:g})",
                            settings_.tolerance, settings_.maxIterations, worst));
        }
        Scalars beta{};
        for (int c = 0; c < M; ++c) {
            restart[c] = active[c] && (std::abs(rho[c]) < eps2 * rHatNorm2[c] || omega[c] == 0.0);
            if (restart[c]) {
                rho[c] = rHatNorm2[c] = rr[c];
                omega[c] = 1.0;
            } else if (active[c]) {
                beta[c] = (rho[c] / rhoOld[c]) * (alpha[c] / omega[c]);
            }
        }
        // p = r + β (p − ω v),  y = D⁻¹ p  (a restarting column: r̂ = r, p = r)
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < M; ++c) {
                const std::size_t e = std::size_t(i) * M + c;
                if (restart[c])
                    rHat[e] = r[e];
                p[e] = r[e] + beta[c] * (p[e] - omega[c] * v[e]);
                y[e] = dInv[i] * p[e];
            }
        // v = A y, (r̂, v)
        Scalars rHatV{};
        for (int i = 0; i < n; ++i) {
            const Row sum = rowTimes(i, y);
            for (int c = 0; c < M; ++c) {
                v[i * M + c] = sum[c];
                rHatV[c] += rHat[i * M + c] * sum[c];
            }
        }
        for (int c = 0; c < M; ++c) // a converged column stays where it is: α = ω = 0
            alpha[c] = active[c] && rHatV[c] != 0.0 ? rho[c] / rHatV[c] : 0.0;
        // s = r − α v,  z = D⁻¹ s,  (s, s)
        Scalars ss{};
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < M; ++c) {
                const std::size_t e = std::size_t(i) * M + c;
                r[e] -= alpha[c] * v[e];
                z[e] = dInv[i] * r[e];
                ss[c] += r[e] * r[e];
            }
        // A column whose s is small enough ends here, x += α y (ω = 0): the last iteration's second
        // product is saved when every column is there.
        std::array<bool, M> halfway;
        for (int c = 0; c < M; ++c)
            halfway[c] = active[c] && ss[c] <= threshold[c];
        Scalars tt{}, ts{};
        if (!std::equal(halfway.begin(), halfway.end(), active.begin())) {
            // t = A z, (t, t), (t, s)
            for (int i = 0; i < n; ++i) {
                const Row sum = rowTimes(i, z);
                for (int c = 0; c < M; ++c) {
                    t[i * M + c] = sum[c];
                    tt[c] += sum[c] * sum[c];
                    ts[c] += sum[c] * r[i * M + c];
                }
            }
        }
        for (int c = 0; c < M; ++c)
            omega[c] = active[c] && !halfway[c] && tt[c] > 0.0 ? ts[c] / tt[c] : 0.0;
        // x += α y + ω z,  r = s − ω t, (r, r), (r̂, r)
        Scalars rHatR{};
        rr = Scalars{};
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < M; ++c) {
                const std::size_t e = std::size_t(i) * M + c;
                x[e] += alpha[c] * y[e] + omega[c] * z[e];
                r[e] -= omega[c] * t[e];
                rr[c] += r[e] * r[e];
                rHatR[c] += rHat[e] * r[e];
            }
        ++iterations;
        for (int c = 0; c < M; ++c) {
            rhoOld[c] = rho[c];
            rho[c] = rHatR[c];
            if (active[c] && rr[c] <= threshold[c])
                active[c] = false;
        }
    }
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < M; ++c)
            X(i, first + c) = x[i * M + c];
    return iterations;
}

std::string BiCgStabSolver::description() const {
    return fmt::format("biCGStab (Jacobi, tolerance {:g})", settings_.tolerance);
}

} // namespace dfdrl
