// Reconstruction of cell vectors from face fluxes (finiteVolume/FluxReconstruction.hpp): the
// fluxes S_f·g of one vector g give back g in every cell, whatever the cells' shapes, and the
// directions a 2D mesh does not resolve stay zero.
#include <gtest/gtest.h>

#include "TestMeshes.hpp"
#include "finiteVolume/FluxReconstruction.hpp"

using namespace dfdrl;

namespace {

void expectExactForUniformVector(const BoxMeshSettings& s) {
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    const FluxReconstruction reconstruction(geo);
    const Vector g(0.7, -1.3, 2.1);
    Eigen::VectorXd flux(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f)
        flux[f] = mesh.faceAreas()[f].dot(g);
    CellGradients r;
    reconstruction.reconstruct(flux, r);
    ASSERT_EQ(r.rows(), mesh.nCells());
    ASSERT_EQ(r.cols(), 3);
    for (Label c = 0; c < mesh.nCells(); ++c)
        for (int d = 0; d < 3; ++d) {
            const double expected = s.twoD && d == 2 ? 0.0 : g[d];
            EXPECT_NEAR(r(c, d), expected, 1e-12) << "cell " << c << " component " << d;
        }
}

} // namespace

TEST(FluxReconstruction, ExactOnDistortedHexes) {
    expectExactForUniformVector(test::distortedHexes());
}
TEST(FluxReconstruction, ExactOnRandomPrisms) {
    expectExactForUniformVector(test::randomPrisms());
}
TEST(FluxReconstruction, ExactOnPrismsIn3D) {
    expectExactForUniformVector(test::prisms3D());
}

// A face that carries no correction (the velocity is prescribed there) still counts in T: the
// reconstructed vector loses its component along that face's normal, as the velocity correction
// must, instead of being scaled up from the other faces.
TEST(FluxReconstruction, FacesWithoutFluxRemoveTheirNormalComponent) {
    BoxMeshSettings s;
    s.nx = 1;
    s.ny = 1;
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    const FluxReconstruction reconstruction(geo);
    const Vector g(1.0, 1.0, 0.0);
    Eigen::VectorXd flux(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        const Vector& S = mesh.faceAreas()[f];
        flux[f] = std::abs(S.x()) > 0.0 ? S.dot(g) : 0.0; // the y faces carry nothing
    }
    CellGradients r;
    reconstruction.reconstruct(flux, r);
    EXPECT_NEAR(r(0, 0), 1.0, 1e-12);
    EXPECT_NEAR(r(0, 1), 0.0, 1e-12);
}
