#pragma once
// A rectangular box of nx × ny × nz hexahedra, for tests and simple cases.  Options make it
// "unstructured" for verification: interior points displaced smoothly, x' = x + a L sin(πξ) sin(πη)
// (non-orthogonal, skewed cells; second-order schemes keep their order), or at random, and each
// hexahedron split into two triangular prisms.
//
// Patches: left (x min), right (x max), bottom (y min), top (y max), then for a 3D box
// back (z min) and front (z max); a 2D box (twoD = true, nz = 1) has one `frontAndBack`
// patch of type empty instead.
#include <cstdint>

#include "mesh/PolyMesh.hpp"

namespace dfdrl {

struct BoxMeshSettings {
    Vector min{0, 0, 0};
    Vector max{1, 1, 0.1};
    int nx = 10, ny = 10, nz = 1;
    bool twoD = true;
    double distortion = 0.0;       // smooth interior displacement amplitude, as a fraction of the box size
    bool randomDistortion = false; // displace each interior point at random instead (non-smooth mesh)
    bool triangles = false;        // split each quad (in x-y) into two triangles
    std::uint64_t seed = 1;        // for the displacement
    std::string xPatchType = "patch", yPatchType = "patch", zPatchType = "patch";
};

PolyMesh buildBoxMesh(const BoxMeshSettings& settings);

} // namespace dfdrl
