#pragma once
// Small meshes of the finite-volume tests: distorted hexahedra, prisms with randomly displaced
// points, and a unit cube in 3D (plain or split into prisms).
#include "mesh/BoxMesh.hpp"

namespace dfdrl::test {

// 7 × 5 hexahedra with the smooth interior displacement of amplitude 0.05.
inline BoxMeshSettings distortedHexes() {
    BoxMeshSettings s;
    s.nx = 7;
    s.ny = 5;
    s.distortion = 0.05;
    return s;
}

// Prisms from quads whose interior points are displaced at random by up to 0.1 h.
inline BoxMeshSettings randomPrisms() {
    BoxMeshSettings s;
    s.nx = 6;
    s.ny = 6;
    s.randomDistortion = true;
    s.distortion = 0.1;
    s.triangles = true;
    return s;
}

inline BoxMeshSettings unitCube(int nx, int ny, int nz) {
    BoxMeshSettings s;
    s.nx = nx;
    s.ny = ny;
    s.nz = nz;
    s.twoD = false;
    s.max = Vector(1, 1, 1);
    return s;
}

// Three layers of prisms in a unit cube.
inline BoxMeshSettings prisms3D() {
    BoxMeshSettings s = unitCube(4, 4, 3);
    s.triangles = true;
    return s;
}

} // namespace dfdrl::test
