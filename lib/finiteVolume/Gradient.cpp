#include "finiteVolume/Gradient.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/LU>

#include "core/Error.hpp"

namespace dfdrl {

GradientScheme gradientSchemeFromName(const std::string& name) {
    if (name == "leastSquares")
        return GradientScheme::leastSquares;
    if (name == "Gauss linear")
        return GradientScheme::gaussLinear;
    throw InputError(
        fmt::format("unknown gradient scheme '{}'; valid choices are: leastSquares, Gauss linear", name));
}

namespace {

// Σ c (φ_N − φ_P) over cell P's neighbours, for NC components and the ND resolved directions
// dirs, gathered cell by cell: each row is written once, with no zeroing pass and no scatter.
// W is the stencil width (0: the mesh's, at run time); with it known at compile time the loop
// over a cell's neighbours unrolls and has no data-dependent branch (1.6-1.9x faster on gridII).
// The rows are those of cells[0 .. count), or of every cell when cells is null; a row is the same
// to the bit either way.
template <int NC, int ND, int W>
void gatherStencil(const FvGeometry& geo, const Eigen::MatrixXd& phi, const bool* resolved, const int* dirs,
                   const Label* cells, Label count, double* g) {
    const int width = W > 0 ? W : geo.lsWidth();
    const Label* nb = geo.lsNeighbours().data();
    const double* coef[ND];
    for (int j = 0; j < ND; ++j)
        coef[j] = geo.lsCoefficients(dirs[j]).data();
    const Label n = geo.nCells();
    const double* values[NC];
    for (int c = 0; c < NC; ++c)
        values[c] = phi.data() + c * n;
    for (Label i = 0; i < count; ++i) {
        const Label P = cells ? cells[i] : i;
        double sum[NC][ND] = {};
        double phiP[NC];
        for (int c = 0; c < NC; ++c)
            phiP[c] = values[c][P];
        for (int k = 0; k < width; ++k) {
            const Label e = width * P + k, N = nb[e];
            for (int c = 0; c < NC; ++c) {
                if (!resolved[c])
                    continue;
                const double diff = values[c][N] - phiP[c];
                for (int j = 0; j < ND; ++j)
                    sum[c][j] += coef[j][e] * diff;
            }
        }
        double* row = g + P * 3 * NC;
        for (int c = 0; c < NC; ++c) {
            row[3 * c] = row[3 * c + 1] = row[3 * c + 2] = 0.0;
            for (int j = 0; j < ND; ++j)
                row[3 * c + dirs[j]] = sum[c][j];
        }
    }
}

// The kernel for the mesh's stencil width and number of resolved directions.
template <int NC, int ND>
void gatherForWidth(const FvGeometry& geo, const Eigen::MatrixXd& phi, const bool* resolved, const int* dirs,
                    const Label* cells, Label count, double* g) {
    switch (geo.lsWidth()) { // triangles, quadrilaterals, tetrahedra and prisms, hexahedra
    case 3:
        return gatherStencil<NC, ND, 3>(geo, phi, resolved, dirs, cells, count, g);
    case 4:
        return gatherStencil<NC, ND, 4>(geo, phi, resolved, dirs, cells, count, g);
    case 5:
        return gatherStencil<NC, ND, 5>(geo, phi, resolved, dirs, cells, count, g);
    case 6:
        return gatherStencil<NC, ND, 6>(geo, phi, resolved, dirs, cells, count, g);
    default:
        return gatherStencil<NC, ND, 0>(geo, phi, resolved, dirs, cells, count, g);
    }
}

template <int NC>
void gatherLeastSquares(const FvGeometry& geo, const Eigen::MatrixXd& phi, const bool* resolved,
                        const int* dirs, int nd, const Label* cells, Label count, double* g) {
    if (nd == 1)
        gatherForWidth<NC, 1>(geo, phi, resolved, dirs, cells, count, g);
    else if (nd == 2)
        gatherForWidth<NC, 2>(geo, phi, resolved, dirs, cells, count, g);
    else
        gatherForWidth<NC, 3>(geo, phi, resolved, dirs, cells, count, g);
}

// The least-squares gradient rows of cells[0 .. count) (all cells when cells is null); boundary faces
// add their part in the order of `faces` (indices into activeBoundaryFaces(), ascending; all when null).
void leastSquaresRows(const FvGeometry& geo, const VolField& field, const Label* cells, Label count,
                      const std::vector<std::size_t>* faces, CellGradients& grad) {
    const PolyMesh& mesh = geo.mesh();
    const int nc = field.nComponents();
    const Eigen::MatrixXd& phi = field.cells();
    const Eigen::MatrixXd& phiB = field.boundary();
    const Label nI = mesh.nInternalFaces();
    // Vector components along directions the mesh does not resolve (z in 2D) stay zero.
    assert(nc == 1 || nc == 3);
    bool resolved[3];
    for (int c = 0; c < nc; ++c)
        resolved[c] = nc == 1 || mesh.solutionDirections()[c];
    double* g = grad.data(); // row-major: cell P's gradient of component c at g + P·3nc + 3c
    const int stride = 3 * nc;
    int dirs[3], nd = 0;
    for (int d = 0; d < 3; ++d)
        if (mesh.solutionDirections()[d])
            dirs[nd++] = d;
    if (nc == 1)
        gatherLeastSquares<1>(geo, phi, resolved, dirs, nd, cells, count, g);
    else
        gatherLeastSquares<3>(geo, phi, resolved, dirs, nd, cells, count, g);
    const auto& active = geo.activeBoundaryFaces();
    const auto& cB = geo.lsBoundary();
    const std::size_t nFaces = faces ? faces->size() : active.size();
    for (std::size_t j = 0; j < nFaces; ++j) {
        const std::size_t i = faces ? (*faces)[j] : j;
        const Label f = active[i].face, P = mesh.owner()[f];
        for (int c = 0; c < nc; ++c)
            if (resolved[c])
                Eigen::Map<Vector>(g + P * stride + 3 * c) += cB[i] * (phiB(f - nI, c) - phi(P, c));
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
        grad.resize(n, 3 * nc);
        leastSquaresRows(geo, field, nullptr, n, nullptr, grad);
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

BoundaryConsistentGradient::BoundaryConsistentGradient(const FvGeometry& geo, const VolField& field,
                                                       GradientScheme scheme)
    : geo_(geo), scheme_(scheme), nComponents_(field.nComponents()) {
    const PolyMesh& mesh = geo.mesh();
    const int nc = nComponents_;
    const Eigen::Vector3i& solD = mesh.solutionDirections();
    const Vector resolved = solD.cast<double>();
    const auto& active = geo.activeBoundaryFaces();
    std::vector<Label> slot(mesh.nCells(), -1);
    std::vector<Eigen::Matrix3d> sums; // Σ_b (1 − w_b) e_b t_bᵀ, per corrected cell and component
    for (std::size_t i = 0; i < active.size(); ++i) {
        const Label f = active[i].face, P = mesh.owner()[f];
        const BoundaryCondition* bc = field.condition(active[i].patch);
        if (!bc)
            continue;
        const Vector t = tangentialOffset(mesh, f);
        const Vector r = mesh.faceCentres()[f] - mesh.cellCentres()[P];
        if (t.squaredNorm() <= 1e-24 * r.squaredNorm())
            continue; // centre on the normal: extrapolation is plain copying
        const Vector eAll = scheme == GradientScheme::leastSquares
                                ? geo.lsBoundary()[i]
                                : Vector(mesh.faceAreas()[f] / mesh.cellVolumes()[P]);
        const Vector e = eAll.cwiseProduct(resolved);
        const Label local = f - bc->patch().start;
        for (int c = 0; c < nc; ++c) {
            const double extrapolated = 1.0 - bc->valueFraction()(local, c);
            if (extrapolated == 0.0 || (nc == 3 && !solD[c]))
                continue;
            if (slot[P] < 0) {
                slot[P] = static_cast<Label>(cells_.size());
                cells_.push_back(P);
                sums.resize(sums.size() + nc, Eigen::Matrix3d::Zero());
            }
            sums[slot[P] * nc + c] += extrapolated * e * t.transpose();
        }
    }
    inverse_.resize(sums.size());
    for (std::size_t j = 0; j < sums.size(); ++j) {
        const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - sums[j];
        // |1 − t·e| is near 1 on any sensible cell; a degenerate one keeps the uncorrected gradient.
        inverse_[j] = Eigen::Matrix3d::Identity();
        if (std::abs(A.determinant()) > 1e-6)
            inverse_[j] = A.inverse();
    }
}

void BoundaryConsistentGradient::correct(CellGradients& grad, const std::vector<std::size_t>* which) const {
    const int nc = nComponents_;
    const std::size_t count = which ? which->size() : cells_.size();
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = which ? (*which)[j] : j;
        for (int c = 0; c < nc; ++c) {
            Eigen::Map<Vector> g(grad.data() + cells_[i] * 3 * nc + 3 * c);
            const Vector g0 = g;
            g = inverse_[i * nc + c] * g0;
        }
    }
}

void BoundaryConsistentGradient::evaluate(VolField& field, CellGradients& grad) const {
    assert(field.nComponents() == nComponents_);
    field.evaluateBoundary();
    cellGradient(geo_, field, scheme_, grad);
    if (cells_.empty())
        return;
    correct(grad, nullptr);
    field.evaluateBoundary(&grad);
}

BoundaryConsistentGradient::Rows BoundaryConsistentGradient::rowsOf(const std::vector<Label>& patches) const {
    const PolyMesh& mesh = geo_.mesh();
    const auto& active = geo_.activeBoundaryFaces();
    std::vector<char> owns(mesh.nCells(), 0);
    for (const auto& b : active)
        if (std::find(patches.begin(), patches.end(), b.patch) != patches.end())
            owns[mesh.owner()[b.face]] = 1;
    Rows rows;
    for (Label P = 0; P < mesh.nCells(); ++P)
        if (owns[P])
            rows.cells.push_back(P);
    for (std::size_t i = 0; i < active.size(); ++i)
        if (owns[mesh.owner()[active[i].face]])
            rows.faces.push_back(i);
    for (std::size_t i = 0; i < cells_.size(); ++i)
        if (owns[cells_[i]])
            rows.corrected.push_back(i);
    return rows;
}

void BoundaryConsistentGradient::evaluateRows(VolField& field, CellGradients& grad, const Rows& rows) const {
    if (scheme_ != GradientScheme::leastSquares || grad.rows() != geo_.nCells())
        return evaluate(field, grad);
    field.evaluateBoundary();
    leastSquaresRows(geo_, field, rows.cells.data(), static_cast<Label>(rows.cells.size()), &rows.faces,
                     grad);
    if (cells_.empty())
        return;
    correct(grad, &rows.corrected);
    field.evaluateBoundary(&grad);
}

} // namespace dfdrl
