// Cell gradients (finiteVolume/Gradient.hpp): least squares is exact for a linear field on any
// mesh, boundary cells included, and leaves the directions a 2D mesh does not resolve at zero.
// The meshes cover the stencil widths 3 (triangles), 4 (quadrilaterals), 5 (prisms), 6 (hexahedra).
#include <cmath>

#include <gtest/gtest.h>

#include "TestMeshes.hpp"
#include "finiteVolume/Gradient.hpp"
#include "finiteVolume/StandardConditions.hpp"

using namespace dfdrl;

namespace {

void expectExactOnLinearField(const BoxMeshSettings& s) {
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    const Eigen::Matrix3d G{{1.0, -2.0, 0.3}, {0.5, 3.0, -1.0}, {7.0, 7.0, 7.0}}; // row c: ∇ of component c
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    for (Label c = 0; c < mesh.nCells(); ++c)
        U.cells().row(c) = (G * mesh.cellCentres()[c]).transpose();
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (patch.type == "empty")
            continue;
        U.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 3));
        for (Label f = patch.start; f < patch.end(); ++f)
            U.boundary().row(f - mesh.nInternalFaces()) = (G * mesh.faceCentres()[f]).transpose();
    }
    CellGradients grad;
    cellGradient(geo, U, GradientScheme::leastSquares, grad);
    ASSERT_EQ(grad.rows(), mesh.nCells());
    ASSERT_EQ(grad.cols(), 9);
    for (Label c = 0; c < mesh.nCells(); ++c)
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) {
                const bool resolved = s.twoD ? k < 2 && d < 2 : true; // z is not resolved in 2D
                const double expected = resolved ? G(k, d) : 0.0;
                EXPECT_NEAR(grad(c, 3 * k + d), expected, 1e-9) << "cell " << c << " d" << k << "/dx" << d;
            }
}

} // namespace

TEST(Gradient, LeastSquaresExactOnDistortedHexes) {
    expectExactOnLinearField(test::distortedHexes());
}

TEST(Gradient, LeastSquaresExactOnRandomPrisms) {
    expectExactOnLinearField(test::randomPrisms());
}

TEST(Gradient, LeastSquaresExactOnDistorted3DHexes) {
    BoxMeshSettings s = test::unitCube(5, 4, 3);
    s.distortion = 0.05;
    expectExactOnLinearField(s);
}

TEST(Gradient, LeastSquaresExactOn3DPrisms) {
    expectExactOnLinearField(test::prisms3D());
}

namespace {

// φ = a·x with a normal to the x patches: fixedValue (exact values) on left/right, zeroGradient on
// the others, where ∂φ/∂n = 0 holds.  The prisms' boundary-cell centres sit h/6 off the face
// normals, so a zero-gradient face value must be extrapolated along the face with ∇φ_P.
void expectConsistentOnLinearField(const BoxMeshSettings& s, GradientScheme scheme, int nComponents) {
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    // component c: φ_c = slopes[c] x + c; a 2D mesh resolves no gradient of the z component
    const Eigen::Vector3d slopes(1.5, -0.7, s.twoD ? 0.0 : 0.25);
    auto exact = [&](const Vector& x, int c) { return slopes[c] * x.x() + c; };
    VolField phi("phi", mesh, nComponents, {0, 0, 0, 0, 0, 0, 0});
    for (Label c = 0; c < mesh.nCells(); ++c)
        for (int k = 0; k < nComponents; ++k)
            phi.cells()(c, k) = exact(mesh.cellCentres()[c], k);
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (patch.type == "empty")
            continue;
        if (patch.name == "left" || patch.name == "right") {
            Eigen::MatrixXd values(patch.size, nComponents);
            for (Label j = 0; j < patch.size; ++j)
                for (int k = 0; k < nComponents; ++k)
                    values(j, k) = exact(mesh.faceCentres()[patch.start + j], k);
            phi.setCondition(i, std::make_unique<FixedValueCondition>(mesh, i, values));
        } else {
            phi.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, nComponents));
        }
    }
    const BoundaryConsistentGradient gradient(geo, phi, scheme);
    EXPECT_TRUE(gradient.correctsAnyCell());
    CellGradients grad;
    gradient.evaluate(phi, grad);
    const Label nI = mesh.nInternalFaces();
    for (Label c = 0; c < mesh.nCells(); ++c)
        for (int k = 0; k < nComponents; ++k) {
            EXPECT_NEAR(grad(c, 3 * k), slopes[k], 1e-9) << "cell " << c << " comp " << k;
            EXPECT_NEAR(grad(c, 3 * k + 1), 0.0, 1e-9) << "cell " << c << " comp " << k;
            EXPECT_NEAR(grad(c, 3 * k + 2), 0.0, 1e-9) << "cell " << c << " comp " << k;
        }
    for (const Patch& patch : mesh.patches()) {
        if (patch.type == "empty")
            continue;
        for (Label f = patch.start; f < patch.end(); ++f)
            for (int k = 0; k < nComponents; ++k)
                EXPECT_NEAR(phi.boundary()(f - nI, k), exact(mesh.faceCentres()[f], k), 1e-12)
                    << patch.name << " face " << f << " comp " << k;
    }
}

} // namespace

TEST(BoundaryConsistentGradient, ExactOnLinearFieldOnPrisms) {
    BoxMeshSettings s;
    s.nx = 8;
    s.ny = 4;
    s.triangles = true;
    expectConsistentOnLinearField(s, GradientScheme::leastSquares, 1);
    expectConsistentOnLinearField(s, GradientScheme::leastSquares, 3);
    // Gauss linear is exact here too: these prisms' internal face centres are midway between the cells.
    expectConsistentOnLinearField(s, GradientScheme::gaussLinear, 1);
}

TEST(BoundaryConsistentGradient, ExactOnLinearFieldOnRandomPrisms) {
    expectConsistentOnLinearField(test::randomPrisms(), GradientScheme::leastSquares, 3);
}

TEST(BoundaryConsistentGradient, ExactOnLinearFieldOn3DPrisms) {
    expectConsistentOnLinearField(test::prisms3D(), GradientScheme::leastSquares, 3);
}

TEST(BoundaryConsistentGradient, NothingToCorrectOnUniformHexes) {
    BoxMeshSettings s;
    s.nx = 4;
    s.ny = 3;
    const PolyMesh mesh = buildBoxMesh(s);
    const FvGeometry geo(mesh);
    VolField phi("phi", mesh, 1, {0, 0, 0, 0, 0, 0, 0});
    for (Label i = 0; i < 4; ++i)
        phi.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    EXPECT_FALSE(BoundaryConsistentGradient(geo, phi, GradientScheme::leastSquares).correctsAnyCell());
}

// After only some patches' values change (a jet's new amplitude), evaluateRows recomputes the rows of
// their cells and gives what a whole evaluate gives, to the bit: on random prisms, whose corner cells
// next to the changed patch are corrected ones (a zero-gradient face off their normal).
TEST(BoundaryConsistentGradient, RowsOfChangedPatchesEqualAWholeEvaluation) {
    const PolyMesh mesh = buildBoxMesh(test::randomPrisms());
    const FvGeometry geo(mesh);
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vector& x = mesh.cellCentres()[c];
        U.cells().row(c) << std::sin(3.0 * x.x()) * x.y(), std::cos(2.0 * x.y()) + x.x() * x.x(), 0.0;
    }
    Label left = -1;
    auto leftValues = [&](double amplitude) {
        const Patch& patch = mesh.patches()[left];
        Eigen::MatrixXd values(patch.size, 3);
        for (Label j = 0; j < patch.size; ++j)
            values.row(j) << amplitude * mesh.faceCentres()[patch.start + j].y(), -amplitude, 0.0;
        return values;
    };
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (patch.type == "empty")
            continue;
        if (patch.name == "left")
            left = i;
        else
            U.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 3));
    }
    ASSERT_GE(left, 0);
    U.setCondition(left, std::make_unique<FixedValueCondition>(mesh, left, leftValues(1.0)));
    const BoundaryConsistentGradient gradient(geo, U, GradientScheme::leastSquares);
    CellGradients grad;
    gradient.evaluate(U, grad);
    const BoundaryConsistentGradient::Rows rows = gradient.rowsOf({left});
    ASSERT_FALSE(rows.corrected.empty()) << "the test wants corrected cells next to the changed patch";
    EXPECT_LT(rows.cells.size(), static_cast<std::size_t>(mesh.nCells()) / 4);

    U.setCondition(left, std::make_unique<FixedValueCondition>(mesh, left, leftValues(-2.5)));
    const CellGradients before = grad;
    gradient.evaluateRows(U, grad, rows);
    const Eigen::MatrixXd boundaryRows = U.boundary();
    CellGradients whole;
    gradient.evaluate(U, whole);
    EXPECT_TRUE(grad == whole) << "max difference " << (grad - whole).cwiseAbs().maxCoeff();
    EXPECT_TRUE(boundaryRows == U.boundary());
    EXPECT_GT((grad - before).cwiseAbs().maxCoeff(), 0.1); // the rows did change
}
