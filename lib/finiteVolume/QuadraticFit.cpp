#include "finiteVolume/QuadraticFit.hpp"

#include <algorithm>

#include <Eigen/SVD>

namespace dfdrl {

namespace {
// The symmetric entries (xx, xy, xz, yy, yz, zz) as index pairs.
constexpr int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
} // namespace

std::vector<SymmetricMatrix> faceSecondMoments(const PolyMesh& mesh) {
    const auto& X = mesh.points();
    std::vector<SymmetricMatrix> J(mesh.nInternalFaces());
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const auto face = mesh.faces()[f];
        const Vector& xf = mesh.faceCentres()[f];
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        for (std::size_t i = 0; i < face.size(); ++i) {
            // ∫ x xᵀ over the triangle (0, a, b) = A/12 (a aᵀ + b bᵀ + (a + b)(a + b)ᵀ)
            const Vector a = X[face[i]] - xf, b = X[face[(i + 1) % face.size()]] - xf;
            const double area = 0.5 * a.cross(b).norm();
            M += area / 12.0 * (a * a.transpose() + b * b.transpose() + (a + b) * (a + b).transpose());
        }
        M /= mesh.faceAreas()[f].norm();
        for (int e = 0; e < 6; ++e)
            J[f][e] = M(pairs[e][0], pairs[e][1]);
    }
    return J;
}

QuadraticFit::QuadraticFit(const FvGeometry& geo) : geo_(geo) {
    const PolyMesh& mesh = geo.mesh();
    const Label n = mesh.nCells(), nI = mesh.nInternalFaces();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& C = mesh.cellCentres();
    const auto& Xf = mesh.faceCentres();
    const Eigen::Vector3i& resolved = mesh.solutionDirections();

    std::vector<std::vector<Label>> neighbours(n);
    for (Label f = 0; f < nI; ++f) {
        neighbours[own[f]].push_back(nei[f]);
        neighbours[nei[f]].push_back(own[f]);
    }
    std::vector<std::vector<Label>> boundaryFaces(n);
    for (const auto& b : geo.activeBoundaryFaces())
        boundaryFaces[own[b.face]].push_back(b.face);

    // The unknowns: the resolved gradient directions, then the resolved Hessian entries.
    std::vector<int> gradientDirs, hessianEntries;
    for (int d = 0; d < 3; ++d)
        if (resolved[d])
            gradientDirs.push_back(d);
    for (int e = 0; e < 6; ++e)
        if (resolved[pairs[e][0]] && resolved[pairs[e][1]])
            hessianEntries.push_back(e);
    const int nG = static_cast<int>(gradientDirs.size()), nU = nG + static_cast<int>(hessianEntries.size());
    // A data point: a cell (label ≥ 0) at its centre, or boundary face nI + (−1 − label) at its centre.
    auto position = [&](Label s) -> const Vector& { return s >= 0 ? C[s] : Xf[nI - 1 - s]; };

    start_.assign(1, 0);
    std::vector<Label> stencil, ring, next;
    for (Label P = 0; P < n; ++P) {
        // Rings of face neighbours, two at first and a third where two do not determine a quadratic
        // (corners of 3D meshes), and the boundary faces of every cell in them.
        stencil.assign(1, P);
        ring.assign(1, P);
        Eigen::MatrixXd A;
        Eigen::JacobiSVD<Eigen::MatrixXd> svd;
        bool determined = false;
        std::vector<Label> data;
        for (int rings = 1; rings <= 3 && !determined; ++rings) {
            next.clear();
            for (const Label j : ring)
                for (const Label k : neighbours[j])
                    if (std::find(stencil.begin(), stencil.end(), k) == stencil.end() &&
                        std::find(next.begin(), next.end(), k) == next.end())
                        next.push_back(k);
            stencil.insert(stencil.end(), next.begin(), next.end());
            ring = next;
            if (rings < 2)
                continue;
            data.assign(stencil.begin() + 1, stencil.end());
            for (const Label j : stencil)
                for (const Label f : boundaryFaces[j])
                    data.push_back(-1 - (f - nI));
            const auto m = static_cast<Eigen::Index>(data.size());
            A.resize(m, nU);
            for (Eigen::Index i = 0; i < m; ++i) {
                const Vector r = position(data[i]) - C[P];
                const double w = 1.0 / r.squaredNorm();
                for (int a = 0; a < nG; ++a)
                    A(i, a) = w * r[gradientDirs[a]];
                for (std::size_t e = 0; e < hessianEntries.size(); ++e) {
                    const int p = pairs[hessianEntries[e]][0], q = pairs[hessianEntries[e]][1];
                    A(i, nG + static_cast<int>(e)) = w * (p == q ? 0.5 * r[p] * r[p] : r[p] * r[q]);
                }
            }
            svd.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
            const Eigen::VectorXd& sv = svd.singularValues();
            determined = m >= nU && sv.size() == nU && sv[nU - 1] > 1e-8 * sv[0];
        }
        if (!determined)
            ++degenerate_;
        const Eigen::VectorXd& sv = svd.singularValues();
        for (std::size_t i = 0; i < data.size(); ++i) {
            SymmetricMatrix h = SymmetricMatrix::Zero();
            if (determined) {
                // Column i of the pseudo-inverse's Hessian rows, times the weight that scaled row i of A.
                const Eigen::VectorXd column = svd.matrixV() * sv.cwiseInverse().asDiagonal() *
                                               svd.matrixU().row(static_cast<Eigen::Index>(i)).transpose() /
                                               (position(data[i]) - C[P]).squaredNorm();
                for (std::size_t e = 0; e < hessianEntries.size(); ++e)
                    h[hessianEntries[e]] = column[nG + static_cast<int>(e)];
            }
            points_.push_back(data[i]);
            weights_.push_back(h);
        }
        start_.push_back(static_cast<Label>(points_.size()));
    }
}

void QuadraticFit::hessians(const VolField& field, Eigen::MatrixXd& H) const {
    const Label n = geo_.nCells();
    const int nc = field.nComponents();
    const Eigen::MatrixXd& cells = field.cells();
    const Eigen::MatrixXd& boundary = field.boundary();
    H.setZero(n, 6 * nc);
    for (Label P = 0; P < n; ++P)
        for (Label k = start_[P]; k < start_[P + 1]; ++k) {
            const Label s = points_[k];
            for (int c = 0; c < nc; ++c) {
                const double du = (s >= 0 ? cells(s, c) : boundary(-1 - s, c)) - cells(P, c);
                H.block<1, 6>(P, 6 * c) += du * weights_[k].transpose();
            }
        }
}

} // namespace dfdrl
