#pragma once
// Meshes and fields shared by the post-processing tests.
#include <functional>

#include "fields/VolField.hpp"
#include "mesh/CylinderChannelMesh.hpp"

namespace dfdrl::test {

/// The coarse Schäfer–Turek channel (≈ 4.5k cells), built once.
inline const PolyMesh& coarseCylinderMesh() {
    static const PolyMesh mesh = buildCylinderChannelMesh(cylinderChannelPreset("coarse"));
    return mesh;
}

/// A field whose cell and boundary-face values are f at the cell and face centres.
inline VolField sampledField(const PolyMesh& mesh, const std::string& name, int nComponents,
                             const std::function<Eigen::RowVectorXd(const Vector&)>& f) {
    VolField field(name, mesh, nComponents, {0, 0, 0, 0, 0, 0, 0});
    for (Label c = 0; c < mesh.nCells(); ++c)
        field.cells().row(c) = f(mesh.cellCentres()[c]);
    for (Label face = mesh.nInternalFaces(); face < mesh.nFaces(); ++face)
        field.boundary().row(face - mesh.nInternalFaces()) = f(mesh.faceCentres()[face]);
    return field;
}

} // namespace dfdrl::test
