#pragma once
// Cell Hessians of a field from a quadratic least-squares fit, exact for quadratic fields on any mesh.
//
// Around each cell P, the values at the centres of its face neighbours and of theirs (a third ring
// where two do not determine a quadratic, as in the corners of 3D meshes), and at the centres of
// those cells' non-empty boundary faces (u_j at x_j, r_j = x_j − x_P), are fitted by
//     u_j − u_P ≈ g·r_j + ½ r_jᵀ H r_j
// in the directions the mesh resolves (2 + 3 unknowns in 2D, 3 + 6 in 3D), with weights 1/|r_j|².
// The pseudo-inverse of each cell's fit is computed once; a cell whose stencil does not determine
// a quadratic (too few or collinear points) gets H = 0.  The gradients of the usual (linear) least
// squares are first order on irregular cells, and so are their own gradients on triangles: a
// Hessian from them is not consistent there, which this one is (tests/finiteVolume).
#include <vector>

#include <Eigen/Core>

#include "fields/VolField.hpp"
#include "finiteVolume/FvGeometry.hpp"

namespace dfdrl {

/// One cell's Hessian of one component: the 6 entries xx, xy, xz, yy, yz, zz.
using SymmetricMatrix = Eigen::Matrix<double, 6, 1>;

/// J_f = (1/|S_f|) ∫_f (x − x_f)(x − x_f)ᵀ dA of every internal face (entries as SymmetricMatrix), from the
/// triangles that join the face's centre to its edges: the face average of a quadratic u is
/// u(x_f) + ½ H:J_f.
std::vector<SymmetricMatrix> faceSecondMoments(const PolyMesh& mesh);

class QuadraticFit {
public:
    explicit QuadraticFit(const FvGeometry& geo);

    /// H: nCells × 6·nc (component c's entries at 6c .. 6c+5) of `field`, whose boundary values must be set.
    void hessians(const VolField& field, Eigen::MatrixXd& H) const;

    /// The cells whose stencil fits no quadratic (H = 0 there).
    Label nDegenerateCells() const { return degenerate_; }

private:
    const FvGeometry& geo_;
    // Per cell: its data points (cells as labels ≥ 0, boundary faces as −1 − (face − nInternalFaces)) and,
    // in the same order, the rows of its pseudo-inverse that give H (6 doubles each).
    std::vector<Label> start_;
    std::vector<Label> points_;
    std::vector<SymmetricMatrix> weights_;
    Label degenerate_ = 0;
};

} // namespace dfdrl
