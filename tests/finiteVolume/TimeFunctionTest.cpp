// Time functions (OpenFOAM's Function1 names and v1912 syntax) against their formulas, their
// errors, and the boundary conditions that use them.
#include <gtest/gtest.h>

#include <cmath>

#include "finiteVolume/BoundaryConditions.hpp"
#include "finiteVolume/StandardConditions.hpp"
#include "finiteVolume/TimeFunction.hpp"
#include "mesh/BoxMesh.hpp"

using namespace dfdrl;

namespace {

double scalarAt(const std::string& text, double t) {
    const foam::Dict d = foam::Dict::parse(text, "0/U");
    const TimeFunctionEntry e = readTimeFunction(d, "Um", 1);
    d.checkAllRead();
    return e.function->value(t)[0];
}

std::string errorOf(const std::string& text, int nComponents = 1) {
    try {
        const foam::Dict d = foam::Dict::parse(text, "0/U");
        readTimeFunction(d, "Um", nComponents);
        d.checkAllRead();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(TimeFunction, ConstantsTablesAndPolynomialsGiveTheirValues) {
    EXPECT_EQ(scalarAt("Um 1.5;", 7.0), 1.5);
    EXPECT_EQ(scalarAt("Um constant 1.5;", 7.0), 1.5);
    EXPECT_EQ(scalarAt("Um { type constant; value 2; }", 7.0), 2.0);
    const std::string table = "Um table ((0 0) (2 1.5) (10 1.5) (11 0.5));";
    EXPECT_EQ(scalarAt(table, -1.0), 0.0); // clamped before the first time
    EXPECT_DOUBLE_EQ(scalarAt(table, 0.5), 0.375);
    EXPECT_DOUBLE_EQ(scalarAt(table, 2.0), 1.5);
    EXPECT_DOUBLE_EQ(scalarAt(table, 10.25), 1.25);
    EXPECT_EQ(scalarAt(table, 20.0), 0.5); // and after the last
    EXPECT_DOUBLE_EQ(scalarAt("Um polynomial ((1.5 0) (-0.5 1) (0.25 2));", 2.0), 1.5 - 1.0 + 1.0);

    const foam::Dict d = foam::Dict::parse("uniformValue table ((0 (0 0 0)) (1 (1 -2 0.5)));", "0/U");
    const Eigen::VectorXd v = readTimeFunction(d, "uniformValue", 3).function->value(0.5);
    EXPECT_EQ(v, Eigen::Vector3d(0.5, -1.0, 0.25));
}

TEST(TimeFunction, SineAndSquareInBothForms) {
    const double A = 0.2, f = 3.0, t0 = 0.1, level = 1.5, scale = 2.0;
    for (const std::string& text :
         {std::string("Um sine; UmCoeffs { amplitude 0.2; frequency 3; scale 2; level 1.5; t0 0.1; }"),
          std::string("Um { type sine; amplitude 0.2; frequency 3; scale 2; level 1.5; t0 0.1; }")})
        for (double t : {0.0, 0.13, 0.77, 4.2})
            EXPECT_NEAR(scalarAt(text, t), A * std::sin(2 * M_PI * f * (t - t0)) * scale + level, 1e-14)
                << text;
    // markSpace 3: +1 for three quarters of each period, −1 for the last quarter
    const std::string square =
        "Um square; UmCoeffs { amplitude 1; frequency 2; scale 1; level 0; markSpace 3; }";
    EXPECT_EQ(scalarAt(square, 0.1), 1.0);   // phase 0.2
    EXPECT_EQ(scalarAt(square, 0.35), 1.0);  // 0.7
    EXPECT_EQ(scalarAt(square, 0.45), -1.0); // 0.9
    EXPECT_EQ(scalarAt(square, 0.6), 1.0);   // 1.2
}

TEST(TimeFunction, BadEntriesNameTheLineAndTheKey) {
    std::string e = errorOf("Um\n  ramp ((0 0) (1 1));");
    EXPECT_NE(e.find("0/U:2"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown time function 'ramp'"), std::string::npos) << e;
    EXPECT_NE(e.find("table"), std::string::npos) << e; // the valid ones listed
    e = errorOf("Um table\n ((0 0)\n  (2 1) (1 3));");
    EXPECT_NE(e.find("0/U:3"), std::string::npos) << e;
    EXPECT_NE(e.find("increasing"), std::string::npos) << e;
    e = errorOf("Um sine;");
    EXPECT_NE(e.find("UmCoeffs"), std::string::npos) << e;
    e = errorOf("Um sine; UmCoeffs { amplitude 1; frequncy 2; scale 1; level 0; }");
    EXPECT_NE(e.find("frequency"), std::string::npos) << e; // the missing key (the typo is then unread)
    e = errorOf("Um { type sine; amplitude 1; frequency 2; scale 1; level 0; phase 3; }");
    EXPECT_NE(e.find("phase"), std::string::npos) << e;
    e = errorOf("Um table ((0 (1 0 0)));"); // a vector where a scalar belongs
    EXPECT_NE(e.find("0/U:1"), std::string::npos) << e;
    e = errorOf("Um table ((0 1.5));", 3);
    EXPECT_NE(e.find("0/U:1"), std::string::npos) << e;
    e = errorOf("Um table ((0 nan));");
    EXPECT_NE(e.find("expected a finite number"), std::string::npos) << e;
    e = errorOf("Um nan;");
    EXPECT_NE(e.find("0/U:1:Um: expected a finite number"), std::string::npos) << e;
}

TEST(TimeFunction, ConditionsFollowTheirFunctionAndWriteItBack) {
    BoxMeshSettings s;
    s.nx = 4;
    s.ny = 3;
    const PolyMesh mesh = buildBoxMesh(s);
    const Label left = mesh.findPatch("left");
    const foam::Dict d = foam::Dict::parse(
        "inlet { type parabolicInlet; Um table ((0 0) (1 1.5)); }\n"
        "wall { type uniformFixedValue; uniformValue sine; uniformValueCoeffs { amplitude 1; frequency 0.5; "
        "scale (0 1 0); level (0.5 0 0); } }",
        "0/U");
    auto inlet = boundaryConditions().create("parabolicInlet", {}, mesh, left, 3, d.subDict("inlet"));
    const ParabolicInletCondition steady(mesh, left, 1.5);
    inlet->update(0.5);
    EXPECT_TRUE(inlet->refValue().isApprox(0.5 * steady.refValue(), 1e-15));
    inlet->update(3.0);
    EXPECT_TRUE(inlet->refValue().isApprox(steady.refValue(), 1e-15));
    const auto entries = inlet->entries();
    ASSERT_FALSE(entries.empty());
    EXPECT_EQ(entries[0], (std::pair<std::string, std::string>{"Um", "table ( ( 0 0 ) ( 1 1.5 ) )"}));

    auto wall = boundaryConditions().create("uniformFixedValue", {}, mesh, left, 3, d.subDict("wall"));
    wall->update(0.5); // sin(π/2) = 1
    for (Label i = 0; i < wall->size(); ++i)
        EXPECT_TRUE(wall->refValue().row(i).isApprox(Eigen::RowVector3d(0.5, 1.0, 0.0), 1e-15));
    ASSERT_EQ(wall->entries().size(), 2u);
    EXPECT_EQ(wall->entries()[1].first, "uniformValueCoeffs");
    // what is written reads back as the same function
    const std::string written = "uniformValue " + wall->entries()[0].second + ";\nuniformValueCoeffs " +
                                wall->entries()[1].second + "\n";
    const foam::Dict again = foam::Dict::parse(written, "1/U");
    EXPECT_NEAR(readTimeFunction(again, "uniformValue", 3).function->value(1.5)[1], -1.0, 1e-14);
}

TEST(TimeFunction, CoefficientsOfATypeThatTakesNoneAreAnError) {
    const std::string e = errorOf("Um table ((0 1) (1 2));\nUmCoeffs { amplitude 1; }");
    EXPECT_NE(e.find("0/U:2"), std::string::npos) << e;
    EXPECT_NE(e.find("amplitude"), std::string::npos) << e;
}
