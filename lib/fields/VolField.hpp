#pragma once
// Cell-centred fields with boundary-face values, and the boundary-condition interface.
//
// A field of nComponents (1: scalar, 3: vector) stores its cell values as an nCells × nc
// matrix and the values on boundary faces as an nBoundaryFaces × nc matrix (row f − nInternalFaces
// for face f).  Each non-empty patch has a BoundaryCondition that sets those values.
//
// Every condition is written in the "mixed" form that keeps the discrete operators constant:
//     u_b = w · u_ref + (1 − w) · u_P,      w ∈ [0, 1] per face and component,
// w = 1 for fixedValue-like conditions, 0 for zeroGradient-like ones; the weights never change
// during a run (so matrices can be factorised once) while u_ref may change every step (jets).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Types.hpp"
#include "io/FoamFile.hpp"
#include "mesh/PolyMesh.hpp"

namespace dfdrl {

/// Cell gradients of an nc-component field: row P holds ∂φ_c/∂x_d at column 3c + d (row-major,
/// so that one cell's gradient is contiguous in the face loops).
using CellGradients = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The part of the offset r = x_f − x_P from boundary face f's owner centre to the face centre that
/// lies in the face's plane, t = r − (r·n) n: what extrapolation with zero normal gradient goes
/// along.  Zero on boundary cells whose centre is on the face normal.
Vector tangentialOffset(const PolyMesh& mesh, Label face);

class BoundaryCondition {
public:
    BoundaryCondition(const PolyMesh& mesh, Label patch, int nComponents);
    virtual ~BoundaryCondition() = default;

    /// The name it is selected by in a field file's boundaryField (`type`).
    virtual std::string type() const = 0;
    /// Refreshes the reference values for time t (time-dependent conditions override this).
    virtual void update(double time) {}
    /// Extra `key value;` entries for the field file (besides type and value).
    virtual std::vector<std::pair<std::string, std::string>> entries() const { return {}; }

    const PolyMesh& mesh() const { return mesh_; }
    Label patchIndex() const { return patch_; }
    const Patch& patch() const { return mesh_.patches()[patch_]; }
    Label size() const { return patch().size; }
    int nComponents() const { return nComponents_; }

    /// Weights w and reference values u_ref, size × nComponents.
    const Eigen::MatrixXd& valueFraction() const { return weight_; }
    const Eigen::MatrixXd& refValue() const { return ref_; }
    /// True when every weight is 1 (the value is prescribed on the whole patch).
    bool fixesValue() const { return weight_.size() == 0 || (weight_.array() == 1.0).all(); }
    /// True when every weight is 0.
    bool isZeroGradient() const { return (weight_.array() == 0.0).all(); }

    /// Boundary-face values from the cell values (rows of the field's boundary matrix).  With the
    /// cell gradients (nCells × 3nc), the extrapolated part is corrected for the tangential offset
    /// between the cell centre and the face centre, which keeps zero-gradient patches second
    /// order on skewed cells:  u_b = w u_ref + (1 − w)(u_P + ∇u_P · t),  t = r − (r·n) n.
    void evaluate(const Eigen::MatrixXd& cellValues, Eigen::Ref<Eigen::MatrixXd> faceValues,
                  const CellGradients* cellGradients = nullptr) const;

protected:
    Eigen::MatrixXd weight_;
    Eigen::MatrixXd ref_;

private:
    const PolyMesh& mesh_;
    Label patch_;
    int nComponents_;
};

class VolField {
public:
    VolField(std::string name, const PolyMesh& mesh, int nComponents, const foam::Dimensions& dimensions);

    const std::string& name() const { return name_; }
    const PolyMesh& mesh() const { return mesh_; }
    int nComponents() const { return nComponents_; }
    const foam::Dimensions& dimensions() const { return dimensions_; } // [kg m s K mol A cd] exponents

    Eigen::MatrixXd& cells() { return cells_; }
    const Eigen::MatrixXd& cells() const { return cells_; }
    Eigen::MatrixXd& boundary() { return boundary_; }
    const Eigen::MatrixXd& boundary() const { return boundary_; }

    /// Condition of patch i (nullptr for empty patches).
    BoundaryCondition* condition(Label patch) { return conditions_[patch].get(); }
    const BoundaryCondition* condition(Label patch) const { return conditions_[patch].get(); }
    void setCondition(Label patch, std::unique_ptr<BoundaryCondition> bc);
    /// Throws MeshError naming the first non-empty patch without a condition.
    void checkConditions() const;

    /// Updates every condition to time t and recomputes the boundary values.
    void updateBoundary(double time);
    /// Recomputes the boundary values from the current cell values (conditions unchanged).
    void evaluateBoundary(const CellGradients* cellGradients = nullptr);

private:
    std::string name_;
    const PolyMesh& mesh_;
    int nComponents_;
    foam::Dimensions dimensions_;
    Eigen::MatrixXd cells_;
    Eigen::MatrixXd boundary_;
    std::vector<std::unique_ptr<BoundaryCondition>> conditions_;
};

} // namespace dfdrl
