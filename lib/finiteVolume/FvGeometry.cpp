#include "finiteVolume/FvGeometry.hpp"

#include <algorithm>

#include <Eigen/Dense>
#include <cmath>

namespace dfdrl {

FvGeometry::FvGeometry(const PolyMesh& mesh) : mesh_(mesh) {
    const Label nF = mesh.nFaces(), nI = mesh.nInternalFaces();
    const auto& C = mesh.cellCentres();
    const auto& Cf = mesh.faceCentres();
    const auto& Sf = mesh.faceAreas();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();

    weights_.resize(nI);
    deltaCoeffs_.resize(nF);
    nonOrth_.assign(nF, Vector::Zero());
    for (Label f = 0; f < nF; ++f) {
        const Vector& S = Sf[f];
        const Vector d = f < nI ? Vector(C[nei[f]] - C[own[f]]) : Vector(Cf[f] - C[own[f]]);
        const double dS = d.dot(S);
        deltaCoeffs_[f] = S.squaredNorm() / dS;
        nonOrth_[f] = S - deltaCoeffs_[f] * d;
        if (f < nI) {
            const Vector n = S.normalized();
            const double dOwn = std::abs(n.dot(Cf[f] - C[own[f]]));
            const double dNei = std::abs(n.dot(C[nei[f]] - Cf[f]));
            weights_[f] = dNei / (dOwn + dNei);
            const double cosAngle = std::min(1.0, dS / (d.norm() * S.norm()));
            maxNonOrthDeg_ = std::max(maxNonOrthDeg_, std::acos(cosAngle) * 180.0 / M_PI);
            if (nonOrth_[f].norm() > 1e-12 * S.norm())
                nonOrthFaces_.push_back(f);
        }
    }
    orthogonal_ = maxNonOrthDeg_ < 1e-6;

    for (Label p = 0; p < static_cast<Label>(mesh.patches().size()); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (patch.type == "empty")
            continue;
        for (Label f = patch.start; f < patch.end(); ++f)
            activeBoundary_.push_back({f, p});
    }

    // Least squares with weights 1/|d|²: M_P = Σ d dᵀ/|d|², c = M_P⁻¹ d/|d|².  Directions the
    // mesh does not resolve (2D) get a unit diagonal so that M stays invertible.
    std::vector<Eigen::Matrix3d> M(mesh.nCells(), Eigen::Matrix3d::Zero());
    auto addDD = [&](Label c, const Vector& d) { M[c] += d * d.transpose() / d.squaredNorm(); };
    for (Label f = 0; f < nI; ++f) {
        const Vector d = C[nei[f]] - C[own[f]];
        addDD(own[f], d);
        addDD(nei[f], d);
    }
    for (const BoundaryFace& b : activeBoundary_)
        addDD(own[b.face], Cf[b.face] - C[own[b.face]]);
    const Eigen::Vector3i& solD = mesh.solutionDirections();
    std::vector<Eigen::Matrix3d> Minv(mesh.nCells());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        for (int k = 0; k < 3; ++k)
            if (!solD[k]) {
                M[c].row(k).setZero();
                M[c].col(k).setZero();
                M[c](k, k) = 1.0;
            }
        Minv[c] = M[c].inverse();
        for (int k = 0; k < 3; ++k)
            if (!solD[k])
                Minv[c](k, k) = 0.0; // no gradient in unresolved directions
    }
    const Label n = mesh.nCells();
    std::vector<int> count(n, 0);
    for (Label f = 0; f < nI; ++f) {
        ++count[own[f]];
        ++count[nei[f]];
    }
    lsWidth_ = n > 0 ? *std::max_element(count.begin(), count.end()) : 0;
    const Label W = lsWidth_;
    lsNeighbours_.resize(W * n);
    for (Label c = 0; c < n; ++c)
        std::fill_n(lsNeighbours_.begin() + W * c, W, c);
    for (auto& coefficients : lsCoefficients_)
        coefficients.assign(W * n, 0.0);
    std::fill(count.begin(), count.end(), 0);
    auto add = [&](Label cell, Label other, const Vector& c) {
        const Label e = W * cell + count[cell]++;
        lsNeighbours_[e] = other;
        for (int d = 0; d < 3; ++d)
            lsCoefficients_[d][e] = c[d];
    };
    for (Label f = 0; f < nI; ++f) {
        const Label P = own[f], N = nei[f];
        const Vector d = C[N] - C[P];
        add(P, N, Minv[P] * d / d.squaredNorm());
        add(N, P, Minv[N] * (-d) / d.squaredNorm());
    }
    lsBoundary_.resize(activeBoundary_.size());
    for (std::size_t i = 0; i < activeBoundary_.size(); ++i) {
        const Label f = activeBoundary_[i].face;
        const Vector d = Cf[f] - C[own[f]];
        lsBoundary_[i] = Minv[own[f]] * d / d.squaredNorm();
    }
}

} // namespace dfdrl
