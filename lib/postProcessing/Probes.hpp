#pragma once
// Field values at points, interpolated inside their cell with the cell gradient
// (φ(x) = φ_P + ∇φ_P·(x − x_P)): exact for linear fields.
//
//   probes:
//     type: probes
//     fields: [p, U]
//     probeLocations: [[0.15, 0.2, 0.005], [0.25, 0.2, 0.005]]
// Output: postProcessing/probes/<startTime>/p.dat and U.dat (a column per probe; U as three
// columns per probe), headers listing the probe locations as OpenFOAM does.
//
// The gradient is least squares over the cell's face neighbours and non-empty boundary faces
// (weights 1/|d|², as finiteVolume/Gradient) and linear in the field values, so an
// interpolation is a fixed weighted sum of a few cell and boundary-face values (PointStencil),
// built once: a sample costs O(stencil), not O(cells), and reads nothing that is built lazily,
// so several threads may sample at once.
#include <utility>

#include "postProcessing/FunctionObject.hpp"

namespace dfdrl {

/// A value at a point as a fixed weighted sum of cell and boundary-face values of a field.
class PointStencil {
public:
    /// φ_P + ∇φ_P·(x − x_P), with ∇φ_P the least-squares gradient of cell P.
    static PointStencil extrapolation(const PolyMesh& mesh, Label cell, const Vector& x);
    /// (1 − t)·a + t·b.
    static PointStencil blend(const PointStencil& a, const PointStencil& b, double t);

    /// The value of component c of `field`.
    double evaluate(const VolField& field, int c) const;

private:
    std::vector<std::pair<Label, double>> cells_;    // (cell, weight)
    std::vector<std::pair<Label, double>> boundary_; // (boundary face f − nInternalFaces, weight)
};

/// Interpolates a field at points (with their cells) using least-squares cell gradients.
class PointInterpolator {
public:
    /// InputError "<context>: point i (x y z) is outside the mesh" for a point in no cell.
    PointInterpolator(const PolyMesh& mesh, std::vector<Vector> points, const std::string& context);
    /// One row per point, one column per component.
    Eigen::MatrixXd sample(const VolField& field) const;
    const std::vector<Vector>& points() const { return points_; }
    const std::vector<Label>& cells() const { return cells_; }
    const std::vector<PointStencil>& stencils() const { return stencils_; }

private:
    std::vector<Vector> points_;
    std::vector<Label> cells_;
    std::vector<PointStencil> stencils_;
};

class Probes : public FunctionObject {
public:
    Probes(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx);
    void execute(const FlowView& flow) override;

private:
    std::vector<std::string> fields_;
    PointInterpolator interpolator_;
    std::vector<std::unique_ptr<DatFile>> files_;
};

} // namespace dfdrl
