#include "finiteVolume/FluxReconstruction.hpp"

#include <array>
#include <cmath>

#include <Eigen/LU>

#include "core/Error.hpp"
#include "finiteVolume/FaceSums.hpp"

namespace dfdrl {

FluxReconstruction::FluxReconstruction(const FvGeometry& geo) : geo_(geo) {
    const PolyMesh& mesh = geo.mesh();
    const Label n = mesh.nCells(), nI = mesh.nInternalFaces();
    const auto& S = mesh.faceAreas();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    unitNormals_.resize(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f)
        unitNormals_[f] = S[f] / S[f].norm();

    std::vector<Eigen::Matrix3d> T(n, Eigen::Matrix3d::Zero());
    for (Label f = 0; f < nI; ++f) {
        const Eigen::Matrix3d t = S[f] * unitNormals_[f].transpose();
        T[own[f]] += t;
        T[nei[f]] += t;
    }
    for (const auto& b : geo.activeBoundaryFaces())
        T[own[b.face]] += S[b.face] * unitNormals_[b.face].transpose();

    const Eigen::Vector3i& resolved = mesh.solutionDirections();
    for (int d = 0; d < 3; ++d)
        if (resolved[d])
            directions_[nDirections_++] = d;
    const int nd = nDirections_;
    inverse_.resize(static_cast<std::size_t>(n) * nd * nd);
    for (Label P = 0; P < n; ++P) {
        for (int d = 0; d < 3; ++d)
            if (!resolved[d]) { // a unit diagonal keeps T invertible; only the resolved block is kept
                T[P].row(d).setZero();
                T[P].col(d).setZero();
                T[P](d, d) = 1.0;
            }
        const double scale = T[P].trace() / 3.0;
        if (!(std::abs(T[P].determinant()) > 1e-12 * scale * scale * scale))
            throw Error(fmt::format(
                "flux reconstruction: the faces of cell {} do not span the resolved directions", P));
        const Eigen::Matrix3d inverse = T[P].inverse();
        for (int i = 0; i < nd; ++i)
            for (int j = 0; j < nd; ++j)
                inverse_[(static_cast<std::size_t>(P) * nd + i) * nd + j] =
                    inverse(directions_[i], directions_[j]);
    }
}

namespace {

// r_P = T_P⁻¹ Σ_f n_f F_f over the ND resolved directions dirs only (the others are zero), as the
// gradients do: in 2D a third of the face sums are left out, and the cells' loop, which the
// loads of T_P⁻¹ bound, reads 4 numbers per cell instead of 9.
template <int ND>
void reconstructResolved(const FvGeometry& geo, const std::vector<Vector>& normals,
                         const std::vector<double>& inverse, const int* dirs, const Eigen::VectorXd& faceFlux,
                         Eigen::MatrixXd& sums, CellGradients& r) {
    const PolyMesh& mesh = geo.mesh();
    const Label n = mesh.nCells();
    const auto& own = mesh.owner();
    // Σ_f n_f F_f first, one column per direction: the same sign from both sides, since n_f F_f
    // does not change when the face's orientation does.
    sums.setZero(n, ND);
    std::array<double*, ND> sum;
    std::array<double, ND> sameSign;
    for (int j = 0; j < ND; ++j) {
        sum[j] = sums.col(j).data();
        sameSign[j] = 1.0;
    }
    accumulateFaceSums<ND>(mesh, sum, sameSign, [&](Label f, Label, Label, double* v) {
        for (int j = 0; j < ND; ++j)
            v[j] = normals[f][dirs[j]] * faceFlux[f];
    });
    for (const auto& b : geo.activeBoundaryFaces())
        for (int j = 0; j < ND; ++j)
            sum[j][own[b.face]] += normals[b.face][dirs[j]] * faceFlux[b.face];
    r.resize(n, 3);
    const double* Ti = inverse.data();
    for (Label P = 0; P < n; ++P, Ti += ND * ND) {
        double* row = r.data() + 3 * P;
        row[0] = row[1] = row[2] = 0.0;
        for (int i = 0; i < ND; ++i) {
            double x = 0.0;
            for (int j = 0; j < ND; ++j)
                x += Ti[ND * i + j] * sum[j][P];
            row[dirs[i]] = x;
        }
    }
}

} // namespace

void FluxReconstruction::reconstruct(const Eigen::VectorXd& faceFlux, CellGradients& r) const {
    if (nDirections_ == 2)
        reconstructResolved<2>(geo_, unitNormals_, inverse_, directions_.data(), faceFlux, sums_, r);
    else if (nDirections_ == 3)
        reconstructResolved<3>(geo_, unitNormals_, inverse_, directions_.data(), faceFlux, sums_, r);
    else
        reconstructResolved<1>(geo_, unitNormals_, inverse_, directions_.data(), faceFlux, sums_, r);
}

} // namespace dfdrl
