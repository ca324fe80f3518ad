#pragma once
// The channel of the solver tests: 2 × 1 (H = 1), one cell thick; patches left, right, bottom, top.
#include "mesh/BoxMesh.hpp"

namespace dfdrl::test {

/// ny cells across and 2 ny along, smoothly distorted by `distortion` (BoxMeshSettings), each
/// quad split into two triangular prisms if `triangles`.
inline BoxMeshSettings channelMesh(int ny, double distortion, bool triangles) {
    BoxMeshSettings s;
    s.max = Vector(2.0, 1.0, 0.1);
    s.nx = 2 * ny;
    s.ny = ny;
    s.distortion = distortion;
    s.triangles = triangles;
    return s;
}

} // namespace dfdrl::test
