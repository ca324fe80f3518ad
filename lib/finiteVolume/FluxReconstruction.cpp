#include "finiteVolume/FluxReconstruction.hpp"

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
    inverse_.resize(n);
    for (Label P = 0; P < n; ++P) {
        for (int d = 0; d < 3; ++d)
            if (!resolved[d]) { // a unit diagonal keeps T invertible; the result is zeroed below
                T[P].row(d).setZero();
                T[P].col(d).setZero();
                T[P](d, d) = 1.0;
            }
        const double scale = T[P].trace() / 3.0;
        if (!(std::abs(T[P].determinant()) > 1e-12 * scale * scale * scale))
            throw Error(fmt::format(
                "flux reconstruction: the faces of cell {} do not span the resolved directions", P));
        inverse_[P] = T[P].inverse();
        for (int d = 0; d < 3; ++d)
            if (!resolved[d])
                inverse_[P](d, d) = 0.0;
    }
}

void FluxReconstruction::reconstruct(const Eigen::VectorXd& faceFlux, CellGradients& r) const {
    const PolyMesh& mesh = geo_.mesh();
    const Label n = mesh.nCells();
    const auto& own = mesh.owner();
    // Σ_f n_f F_f first, in three columns: the same sign from both sides, since n_f F_f does
    // not change when the face's orientation does.
    sums_.setZero(n, 3);
    double* sum[3] = {sums_.col(0).data(), sums_.col(1).data(), sums_.col(2).data()};
    accumulateFaceSums<3>(mesh, {sum[0], sum[1], sum[2]}, {1.0, 1.0, 1.0},
                          [&](Label f, Label, Label, double* v) {
                              for (int d = 0; d < 3; ++d)
                                  v[d] = unitNormals_[f][d] * faceFlux[f];
                          });
    for (const auto& b : geo_.activeBoundaryFaces())
        for (int d = 0; d < 3; ++d)
            sum[d][own[b.face]] += unitNormals_[b.face][d] * faceFlux[b.face];
    r.resize(n, 3);
    for (Label P = 0; P < n; ++P)
        Eigen::Map<Vector>(r.data() + 3 * P) = inverse_[P] * Vector(sum[0][P], sum[1][P], sum[2][P]);
}

} // namespace dfdrl
