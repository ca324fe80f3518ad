#pragma once
// Cell gradients of a field with nc components (fields/VolField.hpp: CellGradients).  Least squares (exact
// for linear fields on any mesh) or Gauss linear.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fields/VolField.hpp"
#include "finiteVolume/FvGeometry.hpp"

namespace dfdrl {

enum class GradientScheme { leastSquares, gaussLinear };
GradientScheme gradientSchemeFromName(const std::string& name); // throws InputError

/// grad must be nCells × 3·nc; boundary values of `field` are used as they are.
void cellGradient(const FvGeometry& geo, const VolField& field, GradientScheme scheme, CellGradients& grad);

/// A field's boundary values and cell gradients, taken consistently with each other.
///
/// Where a condition extrapolates (weight w < 1) onto a face whose centre is off the owner's
/// face normal, its value is  u_b = w u_ref + (1 − w)(u_P + ∇u_P·t_b)  (t_b: tangentialOffset),
/// and it needs ∇u_P, which itself uses u_b.  Evaluating the gradient with u_b = u_P first leaves
/// an O(h) error in u_b over a distance O(h): an O(1) error in ∇u_P on these cells, which makes the
/// solution first order next to zero-gradient patches of triangle/prism meshes.  With the face's
/// coefficient e_b in the gradient (least squares: M_P⁻¹ d/|d|²; Gauss: S/V) both hold at once:
///     ∇u_P = g_P + Σ_b (1 − w_b) e_b (t_b·∇u_P)   ⇒   ∇u_P = A_P g_P,   A_P = (I − Σ_b (1 − w_b) e_b
///     t_bᵀ)⁻¹,
/// where g is the gradient with u_b = w u_ref + (1 − w) u_P.  A_P depends only on the mesh and the
/// conditions' weights (fixed for a run), so it is computed once, per boundary cell and component.
/// A linear field whose normal derivative is zero on the extrapolated faces is then reproduced
/// exactly, gradients and boundary values.
class BoundaryConsistentGradient {
public:
    /// The field's conditions must be set; their weights are read here.
    BoundaryConsistentGradient(const FvGeometry& geo, const VolField& field, GradientScheme scheme);

    /// Sets the field's boundary values and grad (nCells × 3·nc) from its cell values.
    void evaluate(VolField& field, CellGradients& grad) const;

    /// Whether some boundary cell is corrected (false on meshes with no skewed boundary face).
    bool correctsAnyCell() const { return !cells_.empty(); }

    /// The gradient rows that the values on some patches enter: those of the patches' owner cells.
    struct Rows {
        std::vector<Label> cells; // ascending
        std::vector<std::size_t>
            faces; // their active boundary faces (activeBoundaryFaces() indices), ascending
        std::vector<std::size_t> corrected; // the corrected cells among them (indices into cells_)
    };
    Rows rowsOf(const std::vector<Label>& patches) const;
    /// evaluate() after only the conditions of rows' patches changed: the boundary values everywhere,
    /// but the gradient of rows' cells only (a jet's few cells instead of the mesh).  The result is
    /// evaluate()'s to the bit.  Gauss gradients are evaluated whole.
    void evaluateRows(VolField& field, CellGradients& grad, const Rows& rows) const;

private:
    // g ← A_P g for the corrected cells cells_[i] listed (all when null).
    void correct(CellGradients& grad, const std::vector<std::size_t>* which) const;

    const FvGeometry& geo_;
    GradientScheme scheme_;
    int nComponents_;
    std::vector<Label> cells_;             // the corrected cells
    std::vector<Eigen::Matrix3d> inverse_; // A_P of cells_[i], component c at i·nc + c
};

} // namespace dfdrl
