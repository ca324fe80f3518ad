#pragma once
// A polyhedral mesh in OpenFOAM's face-addressed form (constant/polyMesh):
// points, faces (vertex loops), owner and neighbour cells of every face, and the boundary
// patches as contiguous ranges of boundary faces.  Internal faces come first; a face's area
// vector points from its owner to its neighbour (out of the domain on the boundary).
//
// Construction checks the topology and the geometry (see checkMesh()) and throws MeshError
// naming the offending face, cell or patch.
#include <span>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace dfdrl {

struct Patch {
    std::string name;
    std::string type; // polyMesh patch type: patch, wall, empty, symmetryPlane, symmetry, ...
    Label start = 0;  // first face
    Label size = 0;   // number of faces
    std::vector<std::string> inGroups;

    Label end() const { return start + size; }
};

/// Faces as one flat vertex array with offsets (CSR), which keeps large meshes compact.
struct FaceList {
    std::vector<Label> offsets{0}; // size nFaces + 1
    std::vector<Label> vertices;

    Label size() const { return static_cast<Label>(offsets.size()) - 1; }
    std::span<const Label> operator[](Label f) const {
        return {vertices.data() + offsets[f], static_cast<std::size_t>(offsets[f + 1] - offsets[f])};
    }
    void append(std::span<const Label> face) {
        vertices.insert(vertices.end(), face.begin(), face.end());
        offsets.push_back(static_cast<Label>(vertices.size()));
    }
    void append(std::initializer_list<Label> face) {
        append(std::span<const Label>(face.begin(), face.size()));
    }
};

class PolyMesh {
public:
    PolyMesh(std::vector<Vector> points, FaceList faces, std::vector<Label> owner,
             std::vector<Label> neighbour, std::vector<Patch> patches);

    // Topology
    Label nPoints() const { return static_cast<Label>(points_.size()); }
    Label nFaces() const { return faces_.size(); }
    Label nInternalFaces() const { return static_cast<Label>(neighbour_.size()); }
    Label nCells() const { return nCells_; }
    const std::vector<Vector>& points() const { return points_; }
    const FaceList& faces() const { return faces_; }
    const std::vector<Label>& owner() const { return owner_; }
    const std::vector<Label>& neighbour() const { return neighbour_; }
    const std::vector<Patch>& patches() const { return patches_; }
    /// Index of the patch called `name`, or -1.
    Label findPatch(const std::string& name) const;

    // Geometry (OpenFOAM's decomposition: faces into triangles about their centre point,
    // cells into pyramids about an estimated centre).
    const std::vector<Vector>& faceCentres() const { return faceCentres_; }
    const std::vector<Vector>& faceAreas() const { return faceAreas_; } // area-weighted normals
    const std::vector<Vector>& cellCentres() const { return cellCentres_; }
    const std::vector<Scalar>& cellVolumes() const { return cellVolumes_; }

    /// Directions in which the solution varies: 1 for x/y/z unless every face normal to it is on
    /// an `empty` patch (OpenFOAM's solutionD), so a one-cell-thick mesh is solved in 2D.
    const Eigen::Vector3i& solutionDirections() const { return solutionD_; }
    int nSolutionDimensions() const { return solutionD_.sum(); }

    /// Bounding box of the points.
    Vector boundsMin() const;
    Vector boundsMax() const;

    /// Cell containing point x (nearest cell centre, then a walk checked by the face planes); -1 if outside.
    Label findCell(const Vector& x) const;
    /// Whether x lies inside cell c (on the inner side of every face plane; exact for convex cells).
    bool pointInCell(const Vector& x, Label c) const;

    /// Faces of each cell (derived addressing, built on first use).
    const std::vector<std::vector<Label>>& cellFaces() const;

private:
    void checkTopology() const;
    void computeGeometry();
    void checkGeometry() const;
    void computeSolutionDirections();

    std::vector<Vector> points_;
    FaceList faces_;
    std::vector<Label> owner_;
    std::vector<Label> neighbour_;
    std::vector<Patch> patches_;
    Label nCells_ = 0;

    std::vector<Vector> faceCentres_;
    std::vector<Vector> faceAreas_;
    std::vector<Vector> cellCentres_;
    std::vector<Scalar> cellVolumes_;
    Eigen::Vector3i solutionD_{1, 1, 1};
    mutable std::vector<std::vector<Label>> cellFaces_;
};

} // namespace dfdrl
