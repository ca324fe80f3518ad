// The rotating-wall condition (finiteVolume/RotatingWallCondition.hpp): face values against the
// rigid rotation, the normal part removed on a wall that is no circle, the control handle and its
// report, reading, writing and restarting, bad input, the documented example, and OpenFOAM's own
// rotatingWallVelocity giving the same face values (skipped without OpenFOAM).
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"
#include "../io/OpenFoamTools.hpp"
#include "PatchEntry.hpp"

#include <filesystem>
#include <fstream>

#include "fields/ControlledCondition.hpp"
#include "finiteVolume/BoundaryConditions.hpp"
#include "finiteVolume/FieldIO.hpp"
#include "finiteVolume/RotatingWallCondition.hpp"
#include "mesh/BoxMesh.hpp"
#include "mesh/CylinderChannelMesh.hpp"
#include "mesh/PolyMeshIO.hpp"
#include "solvers/IncompressibleFlow.hpp"

using namespace dfdrl;
using dfdrl::test::contains;
using dfdrl::test::createCondition;
using dfdrl::test::errorOf;
using dfdrl::test::patchEntry;

namespace {

const Vector centre{0.2, 0.2, 0.0};

const PolyMesh& cylinderMesh() {
    static const PolyMesh mesh = buildCylinderChannelMesh(cylinderChannelPreset("coarse"));
    return mesh;
}

RotatingWallSettings rotation(double omega, const Vector& origin = centre, const Vector& axis = {0, 0, 1}) {
    return {.origin = origin, .axis = axis, .omega = omega, .signal = "spin"};
}

} // namespace

TEST(RotatingWallCondition, OnTheCylinderItIsTheRigidRotationTangentialAndWithoutFlux) {
    const PolyMesh& mesh = cylinderMesh();
    const Label patch = mesh.findPatch("cylinder");
    const double omega = 3.0;
    const RotatingWallCondition wall(mesh, patch, rotation(omega));
    EXPECT_EQ(wall.type(), "rotatingWallVelocity");
    EXPECT_TRUE(wall.fixesValue());
    const Patch& p = mesh.patches()[patch];
    ASSERT_GT(p.size, 0);
    double flux = 0.0, areas = 0.0;
    for (Label i = 0; i < p.size; ++i) {
        const Vector r = mesh.faceCentres()[p.start + i] - centre;
        const Vector S = mesh.faceAreas()[p.start + i];
        const Eigen::RowVector3d u = wall.refValue().row(i);
        // ω ẑ × r = ω (−r_y, r_x, 0): anticlockwise seen from +z, |u| = ω r
        EXPECT_NEAR(u[0], -omega * r.y(), 1e-14) << i;
        EXPECT_NEAR(u[1], omega * r.x(), 1e-14) << i;
        EXPECT_EQ(u[2], 0.0) << i;
        EXPECT_NEAR(u.norm(), omega * std::hypot(r.x(), r.y()), 1e-14) << i;
        flux += u.dot(S.transpose());
        areas += S.norm();
    }
    EXPECT_LT(std::abs(flux), 1e-15 * omega * 0.05 * areas);
    // The top of the cylinder moves upstream (−x), the bottom downstream.
    Label top = 0, bottom = 0;
    for (Label i = 0; i < p.size; ++i) {
        if (mesh.faceCentres()[p.start + i].y() > mesh.faceCentres()[p.start + top].y())
            top = i;
        if (mesh.faceCentres()[p.start + i].y() < mesh.faceCentres()[p.start + bottom].y())
            bottom = i;
    }
    EXPECT_LT(wall.refValue()(top, 0), 0.0);
    EXPECT_GT(wall.refValue()(bottom, 0), 0.0);
}

TEST(RotatingWallCondition, OnAWallThatIsNoCircleTheNormalPartIsRemoved) {
    // The bottom of the unit box (y = 0) turning about (0.5, 1): ω ẑ × (x − 0.5, −1) = ω (1, x − 0.5);
    // without its normal (y) part the wall is a belt moving at ω along +x.
    BoxMeshSettings box;
    box.nx = 7;
    box.ny = 3;
    const PolyMesh mesh = buildBoxMesh(box);
    const double omega = 2.5;
    const RotatingWallCondition wall(mesh, mesh.findPatch("bottom"), rotation(omega, {0.5, 1.0, 0.0}));
    ASSERT_EQ(wall.size(), 7);
    for (Label i = 0; i < wall.size(); ++i) {
        EXPECT_NEAR(wall.refValue()(i, 0), omega, 1e-15) << i;
        EXPECT_EQ(wall.refValue()(i, 1), 0.0) << i;
        EXPECT_EQ(wall.refValue()(i, 2), 0.0) << i;
    }
    // A 3D box turning about an axis in its plane: the velocity has all components.
    box.twoD = false;
    box.nz = 2;
    const PolyMesh mesh3D = buildBoxMesh(box);
    const RotatingWallCondition tilted(mesh3D, mesh3D.findPatch("bottom"),
                                       rotation(1.0, {0, 1, 0}, {1, 0, 0}));
    for (Label i = 0; i < tilted.size(); ++i) {
        const Vector x = mesh3D.faceCentres()[mesh3D.patches()[mesh3D.findPatch("bottom")].start + i];
        // x̂ × (x, −1, z) = (0, −z, −1); less its y part: (0, 0, −1)
        EXPECT_NEAR(tilted.refValue()(i, 0), 0.0, 1e-15);
        EXPECT_NEAR(tilted.refValue()(i, 1), 0.0, 1e-15);
        EXPECT_NEAR(tilted.refValue()(i, 2), -1.0, 1e-15) << x.transpose();
    }
}

TEST(RotatingWallCondition, TheSignalSetsOmegaWhichItReports) {
    const PolyMesh& mesh = cylinderMesh();
    VolField U("U", mesh, 3, velocityDimensions);
    const Label patch = mesh.findPatch("cylinder");
    U.setCondition(patch, std::make_unique<RotatingWallCondition>(mesh, patch, rotation(0.0)));
    const BoundaryCondition& wall = *U.condition(patch);
    EXPECT_TRUE((wall.refValue().array() == 0.0).all());
    const RotatingWallCondition unit(mesh, patch, rotation(1.0));
    ASSERT_EQ(setControlSignal(U, "spin", -4.0), 1);
    EXPECT_TRUE(wall.refValue() == -4.0 * unit.refValue());
    const auto& controlled = dynamic_cast<const ControlledCondition&>(wall);
    EXPECT_EQ(controlled.control(), -4.0);
    const ControlReport report = controlled.report(1.0, 0.1);
    EXPECT_EQ(report.name, "omega");
    EXPECT_EQ(report.value, -4.0);
}

TEST(RotatingWallCondition, ReadsAPatchEntryAndAWrittenTimeFolderRestartsExactly) {
    const PolyMesh& mesh = cylinderMesh();
    const std::unique_ptr<BoundaryCondition> read = createCondition(
        mesh, "cylinder",
        patchEntry("cylinder",
                   "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (0 0 2);\nomega 1.5;\n"));
    const auto& wall = dynamic_cast<const RotatingWallCondition&>(*read);
    EXPECT_EQ(wall.signalName(), "cylinder"); // the patch's name by default
    EXPECT_EQ(wall.control(), 1.5);
    EXPECT_TRUE(wall.refValue().isApprox(
        RotatingWallCondition(mesh, wall.patchIndex(), rotation(1.5)).refValue(), 1e-15));

    // 0/U with the wall turning, ω changed as an actuator does, written as a time folder and read back.
    const std::filesystem::path dir =
        std::filesystem::path(DFDRL_BINARY_DIR) / "tests" / "rotatingWallRestart";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "U0")
        << "FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
           "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\nboundaryField\n{\n"
           "    inlet { type parabolicInlet; Um 1.5; }\n    outlet { type zeroGradient; }\n"
           "    walls { type noSlip; }\n"
           "    cylinder { type rotatingWallVelocity; origin (0.2 0.2 0); axis (0 0 1); "
           "omega 0; signal spin; }\n"
           "    \"jet.*\" { type noSlip; }\n    frontAndBack { type empty; }\n}\n";
    VolField U = readVolField(dir / "U0", "U", mesh, 3, velocityDimensions);
    ASSERT_EQ(setControlSignal(U, "spin", 0.1 + 1.0 / 3.0), 1);
    U.updateBoundary(0.0);
    writeVolField(U, dir / "U", "0.125");
    const foam::Dict written = foam::Dict::readFile(dir / "U").subDict("boundaryField").subDict("cylinder");
    EXPECT_EQ(written.word("type"), "rotatingWallVelocity");
    EXPECT_EQ(written.word("signal"), "spin");
    const VolField again = readVolField(dir / "U", "U", mesh, 3, velocityDimensions);
    const Label patch = mesh.findPatch("cylinder");
    const auto& a = dynamic_cast<const RotatingWallCondition&>(*U.condition(patch));
    const auto& b = dynamic_cast<const RotatingWallCondition&>(*again.condition(patch));
    EXPECT_EQ(b.control(), 0.1 + 1.0 / 3.0);
    EXPECT_EQ(b.signalName(), "spin");
    EXPECT_TRUE((b.refValue().array() == a.refValue().array()).all());
}

TEST(RotatingWallCondition, BadInputNamesFileLineAndKey) {
    const PolyMesh& mesh = cylinderMesh();
    const std::string zeroAxis = errorOf([&] {
        createCondition(
            mesh, "cylinder",
            patchEntry("cylinder",
                       "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (0 0 0);\nomega 1;\n"));
    });
    EXPECT_TRUE(contains(zeroAxis, "0/U:7:boundaryField.cylinder.axis")) << zeroAxis;
    EXPECT_TRUE(contains(zeroAxis, "must not be zero")) << zeroAxis;

    const std::string inPlane = errorOf([&] {
        createCondition(
            mesh, "cylinder",
            patchEntry("cylinder",
                       "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (1 0 0);\nomega 1;\n"));
    });
    EXPECT_TRUE(contains(inPlane, "0/U:7:boundaryField.cylinder.axis")) << inPlane;
    EXPECT_TRUE(contains(inPlane, "not normal to the plane of the 2D mesh")) << inPlane;

    const std::string noOmega = errorOf([&] {
        createCondition(
            mesh, "cylinder",
            patchEntry("cylinder", "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (0 0 1);\n"));
    });
    EXPECT_TRUE(contains(noOmega, "0/U")) << noOmega;
    EXPECT_TRUE(contains(noOmega, "omega")) << noOmega;

    const std::string typo = errorOf([&] {
        const foam::Dict d = patchEntry(
            "cylinder", "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (0 0 1);\nomega 1;\n"
                        "signl spin;\n");
        createCondition(mesh, "cylinder", d);
        d.checkAllRead();
    });
    EXPECT_TRUE(contains(typo, "0/U:9:boundaryField.cylinder.signl")) << typo;
    EXPECT_TRUE(contains(typo, "signal")) << typo;

    const std::string scalar = errorOf([&] {
        createCondition(
            mesh, "cylinder",
            patchEntry("cylinder",
                       "type rotatingWallVelocity;\norigin (0.2 0.2 0);\naxis (0 0 1);\nomega 1;\n"),
            1);
    });
    EXPECT_TRUE(contains(scalar, "0/U:5:boundaryField.cylinder.type")) << scalar;
    EXPECT_TRUE(contains(scalar, "vector fields only")) << scalar;
}

TEST(RotatingWallCondition, DocumentedExampleParses) {
    // The example entry of docs/case-format.md, as written there.
    std::ifstream in(std::filesystem::path(DFDRL_SOURCE_DIR) / "docs" / "case-format.md");
    ASSERT_TRUE(in.good());
    std::string line, entries;
    while (std::getline(in, line))
        if (line.rfind("cylinder", 0) == 0 && contains(line, "type rotatingWallVelocity;"))
            entries += line + "\n";
    ASSERT_FALSE(entries.empty());
    const foam::Dict d = foam::Dict::parse("boundaryField\n{\n" + entries + "}\n", "docs/case-format.md");
    const std::unique_ptr<BoundaryCondition> wall =
        createCondition(cylinderMesh(), "cylinder", d.subDict("boundaryField").subDict("cylinder"));
    d.checkAllRead();
    EXPECT_EQ(wall->type(), "rotatingWallVelocity");
}

TEST(RotatingWallCondition, OpenFoamEvaluatesItsRotatingWallAsWeDo) {
    // OpenFOAM's rotatingWallVelocity computes the face values itself when the entry has no `value`:
    // postProcess writes them back, to 17 digits.
    DFDRL_REQUIRE_OPENFOAM_TOOL("postProcess");
    const PolyMesh& mesh = cylinderMesh();
    const test::TempCase c("rotatingWall");
    writePolyMesh(mesh, c.dir() / "constant/polyMesh");
    c.write("system/controlDict",
            "application dfdrl;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\n"
            "writeControl timeStep;\nwriteInterval 1;\nwriteFormat ascii;\nwritePrecision 17;\n"
            "timeFormat general;\ntimePrecision 6;\n",
            "controlDict");
    c.write("0/U", "FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
                   "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
                   "boundaryField\n{\n    \"(inlet|outlet)\" { type zeroGradient; }\n"
                   "    \"(walls|jet1|jet2)\" { type noSlip; }\n"
                   "    cylinder { type rotatingWallVelocity; origin (0.2 0.2 0.005); "
                   "axis (0 0 1); omega 10; signal spin; }\n"
                   "    frontAndBack { type empty; }\n}\n");
    const test::ToolResult r =
        test::runOpenFoamTool("postProcess", c.dir(), {"-func", "writeObjects(U)", "-time", "0"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Label patch = mesh.findPatch("cylinder");
    const std::vector<Vector> theirs = foam::Dict::readFile(c.dir() / "0/U")
                                           .subDict("boundaryField")
                                           .subDict("cylinder")
                                           .vectorField("value", mesh.patches()[patch].size);
    const RotatingWallCondition ours(mesh, patch, rotation(10.0, {0.2, 0.2, 0.005}));
    for (Label i = 0; i < ours.size(); ++i)
        for (int d = 0; d < 3;
             ++d) // 1e-16 m/s apart: the round-off of the cross products and the normal part
            EXPECT_NEAR(theirs[i][d], ours.refValue()(i, d), 1e-15) << i << " " << d;
}
