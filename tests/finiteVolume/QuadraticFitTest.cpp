// Cell Hessians from the quadratic fit (finiteVolume/QuadraticFit.hpp): exact for a quadratic field on
// distorted hexahedra, randomly displaced prisms and 3D meshes, boundary cells included, and zero in the
// directions a 2D mesh does not resolve.
#include <gtest/gtest.h>

#include "TestMeshes.hpp"
#include "finiteVolume/QuadraticFit.hpp"
#include "finiteVolume/StandardConditions.hpp"

using namespace dfdrl;

namespace {

// u_c(x) = a_c + b_c·x + ½ xᵀ Q_c x with a different symmetric Q_c per component.
Eigen::Matrix3d hessianOf(int c) {
    Eigen::Matrix3d Q;
    Q << 2.0 + c, -1.0, 0.5 * c, -1.0, 0.3 - c, 0.7, 0.5 * c, 0.7, -1.5;
    return Q;
}

double quadratic(const Vector& x, int c) {
    return 1.0 + c + Vector(0.4, -c, 2.0).dot(x) + 0.5 * x.dot(hessianOf(c) * x);
}

void expectExactOnQuadraticField(const BoxMeshSettings& s) {
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    const QuadraticFit fit(geo);
    EXPECT_EQ(fit.nDegenerateCells(), 0);
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i)
        if (mesh.patches()[i].type != "empty")
            U.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 3));
    for (int c = 0; c < 3; ++c) {
        for (Label P = 0; P < mesh.nCells(); ++P)
            U.cells()(P, c) = quadratic(mesh.cellCentres()[P], c);
        for (Label f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f)
            U.boundary()(f - mesh.nInternalFaces(), c) = quadratic(mesh.faceCentres()[f], c);
    }
    Eigen::MatrixXd H;
    fit.hessians(U, H);
    ASSERT_EQ(H.rows(), mesh.nCells());
    ASSERT_EQ(H.cols(), 18);
    const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (Label P = 0; P < mesh.nCells(); ++P)
        for (int c = 0; c < 3; ++c)
            for (int e = 0; e < 6; ++e) {
                const int p = pairs[e][0], q = pairs[e][1];
                const bool resolved = !s.twoD || (p < 2 && q < 2);
                EXPECT_NEAR(H(P, 6 * c + e), resolved ? hessianOf(c)(p, q) : 0.0, 1e-7)
                    << "cell " << P << " component " << c << " entry " << p << q;
            }
}

} // namespace

TEST(QuadraticFit, ExactOnDistortedHexes) {
    expectExactOnQuadraticField(test::distortedHexes());
}
TEST(QuadraticFit, ExactOnRandomPrisms) {
    expectExactOnQuadraticField(test::randomPrisms());
}
TEST(QuadraticFit, ExactOn3DPrisms) {
    expectExactOnQuadraticField(test::prisms3D());
}
TEST(QuadraticFit, ExactOnDistorted3DHexes) {
    BoxMeshSettings s = test::unitCube(5, 4, 3);
    s.distortion = 0.05;
    expectExactOnQuadraticField(s);
}

// A face of the 2D box is a rectangle of length ℓ in the plane and depth δ: J = ℓ²/12 t tᵀ + δ²/12 z zᵀ.
TEST(QuadraticFit, FaceSecondMomentsOfRectangles) {
    BoxMeshSettings s;
    s.min = Vector(0.0, 0.0, 0.0);
    s.max = Vector(2.0, 1.0, 0.1);
    s.nx = 4;
    s.ny = 5;
    const PolyMesh mesh = buildBoxMesh(s);
    const std::vector<SymmetricMatrix> J = faceSecondMoments(mesh);
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const Vector n = mesh.faceAreas()[f].normalized();
        const double length =
            std::abs(n.x()) > 0.5 ? 1.0 / 5 : 2.0 / 4; // x-normal faces span dy, y-normal dx
        const Vector t = std::abs(n.x()) > 0.5 ? Vector(0, 1, 0) : Vector(1, 0, 0);
        const Eigen::Matrix3d expected = length * length / 12.0 * t * t.transpose() +
                                         0.01 / 12.0 * Vector(0, 0, 1) * Vector(0, 0, 1).transpose();
        const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
        for (int e = 0; e < 6; ++e)
            EXPECT_NEAR(J[f][e], expected(pairs[e][0], pairs[e][1]), 1e-14) << "face " << f << " entry " << e;
    }
}
