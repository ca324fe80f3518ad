#include <gtest/gtest.h>

#include <numeric>

#include "mesh/BoxMesh.hpp"

using namespace dfdrl;

namespace {
double totalVolume(const PolyMesh& m) {
    return std::accumulate(m.cellVolumes().begin(), m.cellVolumes().end(), 0.0);
}
} // namespace

TEST(BoxMesh, TwoDimensionalHexMesh) {
    BoxMeshSettings s;
    s.nx = 4;
    s.ny = 3;
    const PolyMesh m = buildBoxMesh(s);
    EXPECT_EQ(m.nCells(), 12);
    EXPECT_EQ(m.nInternalFaces(), 3 * 3 + 4 * 2);
    EXPECT_NEAR(totalVolume(m), 0.1, 1e-14);
    EXPECT_EQ(m.solutionDirections(), Eigen::Vector3i(1, 1, 0));
    EXPECT_EQ(m.patches().back().name, "frontAndBack");
    EXPECT_EQ(m.patches().back().size, 24);
    // upper-triangular order of internal faces
    for (Label f = 1; f < m.nInternalFaces(); ++f) {
        const bool ordered = m.owner()[f - 1] < m.owner()[f] ||
                             (m.owner()[f - 1] == m.owner()[f] && m.neighbour()[f - 1] < m.neighbour()[f]);
        EXPECT_TRUE(ordered) << "face " << f;
    }
}

TEST(BoxMesh, DistortedPrismMeshKeepsVolumeAndClosure) {
    BoxMeshSettings s;
    s.nx = 6;
    s.ny = 5;
    s.distortion = 0.3;
    s.randomDistortion = true;
    s.triangles = true;
    const PolyMesh m = buildBoxMesh(s); // the constructor checks closure and orientation
    EXPECT_EQ(m.nCells(), 60);
    EXPECT_NEAR(totalVolume(m), 0.1, 1e-13);
}

TEST(BoxMesh, ThreeDimensionalBox) {
    BoxMeshSettings s;
    s.nx = 3;
    s.ny = 3;
    s.nz = 3;
    s.twoD = false;
    s.max = Vector(1, 1, 1);
    const PolyMesh m = buildBoxMesh(s);
    EXPECT_EQ(m.nCells(), 27);
    EXPECT_EQ(m.nSolutionDimensions(), 3);
    EXPECT_NEAR(totalVolume(m), 1.0, 1e-13);
    EXPECT_EQ(m.findCell(Vector(0.5, 0.5, 0.5)),
              m.findCell(m.cellCentres()[m.findCell(Vector(0.5, 0.5, 0.5))]));
    EXPECT_EQ(m.findCell(Vector(1.5, 0.5, 0.5)), -1);
}
