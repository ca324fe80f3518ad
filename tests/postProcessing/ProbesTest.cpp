// Point interpolation (postProcessing/Probes.hpp): exact for linear fields, independent of
// the field it was built for, and a point outside the mesh named by its index.
#include <gtest/gtest.h>

#include "FieldTestSupport.hpp"
#include "postProcessing/Probes.hpp"

using namespace dfdrl;
using dfdrl::test::coarseCylinderMesh;
using dfdrl::test::sampledField;

namespace {

Eigen::RowVectorXd linearVector(const Vector& x) {
    Eigen::RowVectorXd v(3);
    v << 1.0 + 2.0 * x.x() - 3.0 * x.y(), -0.5 + 4.0 * x.x() + 1.5 * x.y(), 0.0;
    return v;
}

// Points near the wall, in the wake and near the channel walls.
const std::vector<Vector> points{
    {0.149, 0.2, 0.005}, {0.2, 0.2505, 0.0}, {0.5, 0.11, 0.01}, {1.9, 0.4, 0.005}, {0.01, 0.01, 0.003}};

} // namespace

TEST(PointInterpolator, ExactForLinearScalarAndVectorFields) {
    const PolyMesh& mesh = coarseCylinderMesh();
    const PointInterpolator interpolator(mesh, points, "test");
    const VolField p = sampledField(mesh, "p", 1, [](const Vector& x) {
        return Eigen::RowVectorXd::Constant(1, 0.7 - 1.1 * x.x() + 2.3 * x.y());
    });
    const VolField U = sampledField(mesh, "U", 3, linearVector);
    const Eigen::MatrixXd pAt = interpolator.sample(p);
    const Eigen::MatrixXd UAt = interpolator.sample(U);
    ASSERT_EQ(pAt.rows(), static_cast<Eigen::Index>(points.size()));
    ASSERT_EQ(UAt.cols(), 3);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vector& x = points[i];
        EXPECT_NEAR(pAt(i, 0), 0.7 - 1.1 * x.x() + 2.3 * x.y(), 1e-12) << "point " << i;
        for (int c = 0; c < 2; ++c)
            EXPECT_NEAR(UAt(i, c), linearVector(x)(c), 1e-12) << "point " << i << " component " << c;
        // the point is interpolated, not the cell centre's value taken
        EXPECT_GT((mesh.cellCentres()[interpolator.cells()[i]] - x).head<2>().norm(), 1e-6);
    }
}

TEST(PointInterpolator, PointOutsideTheMeshIsNamedByIndex) {
    const std::vector<Vector> bad{{0.3, 0.2, 0.005}, {0.2, 0.2, 0.005}}; // the second is inside the cylinder
    try {
        PointInterpolator(coarseCylinderMesh(), bad, "controlDict:12:probeLocations");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "controlDict:12:probeLocations: point 1 (0.2 0.2 0.005) is outside the mesh");
    }
}
