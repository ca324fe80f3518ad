#pragma once
// Cell vectors from face fluxes, as OpenFOAM's fvc::reconstruct:
//     r_P = T_P⁻¹ Σ_f (S_f/|S_f|) F_f,    T_P = Σ_f S_f S_fᵀ / |S_f|,
// over the cell's internal and non-empty boundary faces.  For F_f = S_f·g with one vector g on
// every face, r_P = g exactly, whatever the cells' shapes.
//
// The projection uses it so that the cell velocity is corrected by exactly what corrected the
// face fluxes: with the cell gradient of δp instead (least squares), the two differ by the
// non-orthogonal part k_f·∇δp that the compact face correction leaves out, and on the O-grid's
// 42° cells that mismatch grows into a blow-up unless a second pressure solve removes it.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "fields/VolField.hpp"
#include "finiteVolume/FvGeometry.hpp"

namespace dfdrl {

class FluxReconstruction {
public:
    explicit FluxReconstruction(const FvGeometry& geo);

    /// faceFlux: one value per face (those of empty patches are not read).  r: nCells × 3; the
    /// components along directions the mesh does not resolve (z in 2D) are zero.
    void reconstruct(const Eigen::VectorXd& faceFlux, CellGradients& r) const;

private:
    const FvGeometry& geo_;
    std::vector<Vector> unitNormals_; // S_f/|S_f| on every face
    std::array<int, 3> directions_{}; // the resolved directions, nDirections_ of them
    int nDirections_ = 0;
    std::vector<double> inverse_;  // T_P⁻¹ in the resolved directions, row-major, per cell
    mutable Eigen::MatrixXd sums_; // work: Σ_f n_f F_f by component
};

} // namespace dfdrl
