#pragma once
// Face data of the finite-volume discretisation, computed once per mesh.
//
// For a face with area vector S between cell centres P and N (d = x_N − x_P; on the boundary
// d = x_f − x_P) the normal gradient is split in OpenFOAM's over-relaxed way:
//     S · ∇φ ≈ a_f (φ_N − φ_P) + k_f · (∇φ)_f,   a_f = |S|² / (d · S),   k_f = S − a_f d,
// the first part implicit (compact, symmetric matrices), the second an explicit correction.
// Linear interpolation uses the weight w_f = (N-side distance) / (P-to-N distance) along S.
#include <vector>

#include <Eigen/Core>

#include "mesh/PolyMesh.hpp"

namespace dfdrl {

class FvGeometry {
public:
    explicit FvGeometry(const PolyMesh& mesh);

    const PolyMesh& mesh() const { return mesh_; }
    Label nCells() const { return mesh_.nCells(); }
    Label nInternalFaces() const { return mesh_.nInternalFaces(); }

    /// Interpolation weight of the owner on each internal face.
    const std::vector<double>& weights() const { return weights_; }
    /// a_f on every face (boundary included).
    const std::vector<double>& deltaCoeffs() const { return deltaCoeffs_; }
    /// k_f on every face; zero vectors on an orthogonal mesh.
    const std::vector<Vector>& nonOrthCorrection() const { return nonOrth_; }
    bool isOrthogonal() const { return orthogonal_; }
    /// The internal faces whose k_f is not negligible (|k_f| > 1e-12 |S_f|), in order: the explicit
    /// non-orthogonal corrections loop over these only (on the cylinder meshes, a third of them).
    const std::vector<Label>& nonOrthogonalFaces() const { return nonOrthFaces_; }
    double maxNonOrthogonality() const { return maxNonOrthDeg_; }

    /// Boundary faces that carry fluxes: all but those of empty patches, as (face, patch) pairs.
    struct BoundaryFace {
        Label face;
        Label patch;
    };
    const std::vector<BoundaryFace>& activeBoundaryFaces() const { return activeBoundary_; }

    /// Least-squares gradient stencils such that  grad_P = Σ c (φ_other − φ_P),  stored cell by
    /// cell with a fixed width W = lsWidth() (the most internal neighbours of any cell): cell P's
    /// neighbours are lsNeighbours()[W P .. W P + W), padded with P itself, and component d of
    /// their vectors c is at the same positions of lsCoefficients(d), padded with 0.  A gradient
    /// is so gathered and written once per cell, in loops of the same length for every cell.
    /// Then one vector per active boundary face in lsBoundary().
    int lsWidth() const { return lsWidth_; }
    const std::vector<Label>& lsNeighbours() const { return lsNeighbours_; }
    const std::vector<double>& lsCoefficients(int direction) const { return lsCoefficients_[direction]; }
    const std::vector<Vector>& lsBoundary() const { return lsBoundary_; }

private:
    const PolyMesh& mesh_;
    std::vector<double> weights_;
    std::vector<double> deltaCoeffs_;
    std::vector<Vector> nonOrth_;
    bool orthogonal_ = true;
    std::vector<Label> nonOrthFaces_;
    double maxNonOrthDeg_ = 0.0;
    std::vector<BoundaryFace> activeBoundary_;
    int lsWidth_ = 0;
    std::vector<Label> lsNeighbours_;
    std::vector<double> lsCoefficients_[3];
    std::vector<Vector> lsBoundary_;
};

} // namespace dfdrl
