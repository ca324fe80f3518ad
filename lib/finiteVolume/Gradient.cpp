#include "finiteVolume/Gradient.hpp"

#include <cassert>

#include "core/Error.hpp"

namespace dfdrl {

GradientScheme gradientSchemeFromName(const std::string& name) {
    if (name == "leastSquares")
        return GradientScheme::leastSquares;
    if (name == "Gauss linear")
        return GradientScheme::gaussLinear;
    throw InputError(fmt::format("unknown gradient scheme '{}'; valid choices are: leastSquares, Gauss linear", name));
}

namespace {

// Σ c (φ_N − φ_P) over cell P's neighbours for all NC components at once, gathered cell by cell:
// each row is written once, with no zeroing pass and no scatter.
template <int NC>
void gatherLeastSquares(const FvGeometry& geo, const Eigen::MatrixXd& phi, const bool* resolved, double* g) {
    const auto& start = geo.lsStart();
    const auto& nb = geo.lsNeighbours();
    const auto& coef = geo.lsCoefficients();
    for (Label P = 0; P < geo.nCells(); ++P) {
        Vector sum[NC];
        double phiP[NC];
        for (int c = 0; c < NC; ++c) {
            sum[c].setZero();
            phiP[c] = phi(P, c);
        }
        for (Label e = start[P]; e < start[P + 1]; ++e) {
            const Label N = nb[e];
            for (int c = 0; c < NC; ++c)
                if (resolved[c])
                    sum[c] += coef[e] * (phi(N, c) - phiP[c]);
        }
        for (int c = 0; c < NC; ++c)
            Eigen::Map<Vector>(g + (P * NC + c) * 3) = sum[c];
    }
}

} // namespace

void cellGradient(const FvGeometry& geo, const VolField& field, GradientScheme scheme, CellGradients& grad) {
    const PolyMesh& mesh = geo.mesh();
    const int nc = field.nComponents();
    const Eigen::MatrixXd& phi = field.cells();
    const Eigen::MatrixXd& phiB = field.boundary();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Label n = mesh.nCells(), nI = mesh.nInternalFaces();

    if (scheme == GradientScheme::leastSquares) {
        // Vector components along directions the mesh does not resolve (z in 2D) stay zero.
        assert(nc == 1 || nc == 3);
        bool resolved[3];
        for (int c = 0; c < nc; ++c)
            resolved[c] = nc == 1 || mesh.solutionDirections()[c];
        grad.resize(n, 3 * nc);
        double* g = grad.data(); // row-major: cell P's gradient of component c at g + P·3nc + 3c
        const int stride = 3 * nc;
        if (nc == 1)
            gatherLeastSquares<1>(geo, phi, resolved, g);
        else
            gatherLeastSquares<3>(geo, phi, resolved, g);
        const auto& active = geo.activeBoundaryFaces();
        const auto& cB = geo.lsBoundary();
        for (std::size_t i = 0; i < active.size(); ++i) {
            const Label f = active[i].face, P = own[f];
            for (int c = 0; c < nc; ++c)
                if (resolved[c])
                    Eigen::Map<Vector>(g + P * stride + 3 * c) += cB[i] * (phiB(f - nI, c) - phi(P, c));
        }
        return;
    }

    // Gauss linear: (1/V) Σ φ_f S_f
    grad.setZero(n, 3 * nc);
    const auto& S = mesh.faceAreas();
    const auto& w = geo.weights();
    for (Label f = 0; f < nI; ++f) {
        const Label P = own[f], N = nei[f];
        for (int c = 0; c < nc; ++c) {
            const double phiF = w[f] * phi(P, c) + (1.0 - w[f]) * phi(N, c);
            for (int d = 0; d < 3; ++d) {
                grad(P, 3 * c + d) += phiF * S[f][d];
                grad(N, 3 * c + d) -= phiF * S[f][d];
            }
        }
    }
    for (const auto& b : geo.activeBoundaryFaces()) {
        const Label f = b.face, P = own[f];
        for (int c = 0; c < nc; ++c)
            for (int d = 0; d < 3; ++d)
                grad(P, 3 * c + d) += phiB(f - nI, c) * S[f][d];
    }
    const auto& V = mesh.cellVolumes();
    const Eigen::Vector3i& solD = mesh.solutionDirections();
    for (Label P = 0; P < mesh.nCells(); ++P)
        for (int c = 0; c < nc; ++c)
            for (int d = 0; d < 3; ++d)
                grad(P, 3 * c + d) = solD[d] ? grad(P, 3 * c + d) / V[P] : 0.0;
}

} // namespace dfdrl
