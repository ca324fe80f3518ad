#pragma once
// Assembles a PolyMesh in OpenFOAM's ordering from faces given in any order.
//
//   MeshBuilder b(points, {"inlet", "patch"}, {"walls", "wall"}, ...);
//   b.addInternalFace({0, 1, 5, 4}, cellA, cellB);   // any orientation, any order
//   b.addBoundaryFace({...}, cell, patchIndex);      // any orientation
//   PolyMesh mesh = b.build();
//
// build() orients every face (internal: from the lower-numbered cell to the higher one;
// boundary: out of its cell), sorts internal faces upper-triangularly (by owner, then
// neighbour) and groups boundary faces by patch in the order the patches were declared.
#include <string>
#include <vector>

#include "mesh/PolyMesh.hpp"

namespace dfdrl {

class MeshBuilder {
public:
    struct PatchSpec {
        std::string name;
        std::string type; // patch, wall, empty, symmetryPlane, ...
    };

    MeshBuilder(std::vector<Vector> points, std::vector<PatchSpec> patches);

    Label nPatches() const { return static_cast<Label>(patches_.size()); }
    const std::vector<Vector>& points() const { return points_; }

    void addInternalFace(std::initializer_list<Label> vertices, Label cellA, Label cellB);
    void addInternalFace(const std::vector<Label>& vertices, Label cellA, Label cellB);
    void addBoundaryFace(std::initializer_list<Label> vertices, Label cell, Label patch);
    void addBoundaryFace(const std::vector<Label>& vertices, Label cell, Label patch);

    /// Cell centres are needed to orient faces; pass them if known, else they are estimated from
    /// the mean of each cell's face vertices.
    PolyMesh build(const std::vector<Vector>* cellCentres = nullptr) const;

private:
    struct RawFace {
        std::vector<Label> vertices;
        Label cellA;
        Label cellB; // -1 on the boundary
        Label patch; // -1 for internal faces
    };
    std::vector<Vector> points_;
    std::vector<PatchSpec> patches_;
    std::vector<RawFace> faces_;
};

} // namespace dfdrl
