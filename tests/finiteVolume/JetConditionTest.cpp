// The synthetic-jet condition (finiteVolume/JetCondition.hpp): profile shapes, the wall-normal
// direction and sign convention, the synthetic pair's zero net mass flux, reading and writing
// patch entries (restart), bad input, the control handle, and a short coupled run.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"
#include "PatchEntry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fields/ControlledCondition.hpp"
#include "finiteVolume/BoundaryConditions.hpp"
#include "finiteVolume/FieldIO.hpp"
#include "finiteVolume/JetCondition.hpp"
#include "finiteVolume/StandardConditions.hpp"
#include "mesh/Azimuth.hpp"
#include "mesh/CylinderChannelMesh.hpp"
#include "solvers/IncompressibleFlow.hpp"

using namespace dfdrl;
using dfdrl::test::contains;
using dfdrl::test::createCondition;
using dfdrl::test::errorOf;
using dfdrl::test::patchEntry;

namespace {

const Vector centre{0.2, 0.2, 0.0};

const PolyMesh& gridII() {
    static const PolyMesh mesh = buildCylinderChannelMesh(cylinderChannelPreset("gridII"));
    return mesh;
}

JetConditionSettings jetSettings(int sign, double amplitude, JetProfile profile = JetProfile::parabolic) {
    JetConditionSettings s;
    s.profile = profile;
    s.centre = centre;
    s.sign = sign;
    s.amplitude = amplitude;
    return s;
}

// The blowing flow rate per unit depth of a condition's current face values.
double flowRate(const JetCondition& jet) {
    return jetFlowRate(jet.mesh(), jet.patchIndex(), jet.refValue());
}

} // namespace

TEST(JetProfile, ShapesAreOneAtTheCentreAndZeroAtTheEnds) {
    for (JetProfile profile : {JetProfile::parabolic, JetProfile::cosine}) {
        EXPECT_DOUBLE_EQ(jetProfileShape(profile, 0.0), 1.0) << toString(profile);
        EXPECT_NEAR(jetProfileShape(profile, 0.5), 0.0, 1e-15) << toString(profile);
        EXPECT_NEAR(jetProfileShape(profile, -0.5), 0.0, 1e-15) << toString(profile);
        // Symmetric and decreasing away from the centre.
        for (double s = 0.05; s < 0.5; s += 0.05) {
            EXPECT_DOUBLE_EQ(jetProfileShape(profile, s), jetProfileShape(profile, -s));
            EXPECT_LT(jetProfileShape(profile, s), jetProfileShape(profile, s - 0.05));
        }
        // c_g = ∫ g over [−1/2, 1/2], by the midpoint rule with 10⁵ points.
        const int n = 100000;
        double integral = 0.0;
        for (int i = 0; i < n; ++i)
            integral += jetProfileShape(profile, -0.5 + (i + 0.5) / n) / n;
        EXPECT_NEAR(integral, jetProfileMean(profile), 1e-9) << toString(profile);
    }
    EXPECT_DOUBLE_EQ(jetProfileShape(JetProfile::parabolic, 0.25), 0.75);
    EXPECT_NEAR(jetProfileShape(JetProfile::cosine, 0.25), std::sqrt(0.5), 1e-15);
    EXPECT_EQ(jetProfileFromString("cosine"), JetProfile::cosine);
    EXPECT_THROW(jetProfileFromString("tophat"), InputError);
}

TEST(JetCondition, ArcIsTakenFromThePatchFaces) {
    const PolyMesh& mesh = gridII();
    const JetCondition jet1(mesh, mesh.findPatch("jet1"), jetSettings(1, 1.0));
    const JetCondition jet2(mesh, mesh.findPatch("jet2"), jetSettings(-1, 1.0));
    EXPECT_NEAR(jet1.arcCentre(), 90.0, 1e-9);
    EXPECT_NEAR(jet2.arcCentre(), 270.0, 1e-9);
    EXPECT_NEAR(jet1.arcWidth(), 10.0, 1e-9);
    EXPECT_NEAR(jet2.arcWidth(), 10.0, 1e-9);
    EXPECT_NEAR(jet1.radius(), 0.05, 1e-12);
    EXPECT_NEAR(jet1.depth(), 0.01, 1e-12);
    EXPECT_NEAR(jet1.arcLength(), 0.05 * degreesToRadians(10.0), 1e-12);
}

TEST(JetCondition, VelocityIsWallNormalAndPositiveAmplitudeBlows) {
    const PolyMesh& mesh = gridII();
    for (const char* name : {"jet1", "jet2"}) {
        const JetCondition jet(mesh, mesh.findPatch(name), jetSettings(1, 2.0));
        const Patch& p = jet.patch();
        for (Label i = 0; i < p.size; ++i) {
            const Vector u = jet.refValue().row(i).transpose();
            Vector radial = mesh.faceCentres()[p.start + i] - centre;
            radial.z() = 0.0; // the face centre is at mid-depth
            radial.normalize();
            EXPECT_GT(u.dot(radial), 0.0)
                << name << " face " << i << ": sign +1 must blow out of the cylinder";
            EXPECT_NEAR(u.cross(radial).norm(), 0.0, 1e-12 * u.norm()) << name << " face " << i;
            EXPECT_EQ(u.z(), 0.0);
        }
        EXPECT_GT(flowRate(jet), 0.0) << name;
        EXPECT_TRUE(jet.fixesValue());
        const JetCondition suction(mesh, mesh.findPatch(name), jetSettings(-1, 2.0));
        EXPECT_LT(flowRate(suction), 0.0) << name << ": sign −1 sucks";
        EXPECT_DOUBLE_EQ(flowRate(suction), -flowRate(jet));
    }
}

TEST(JetCondition, FacesFollowTheProfile) {
    const PolyMesh& mesh = gridII();
    for (JetProfile profile : {JetProfile::parabolic, JetProfile::cosine}) {
        const double A = 1.5;
        const JetCondition jet(mesh, mesh.findPatch("jet1"), jetSettings(1, A, profile));
        const Patch& p = jet.patch();
        ASSERT_EQ(p.size, 4); // gridII: four faces across each jet
        std::vector<double> speed(p.size), g(p.size);
        for (Label i = 0; i < p.size; ++i) {
            speed[i] = jet.refValue().row(i).norm();
            const double theta = paperAzimuthOf(mesh.faceCentres()[p.start + i], centre);
            g[i] = jetProfileShape(profile, (theta - jet.arcCentre()) / jet.arcWidth());
        }
        // |u_f| = k A g(θ_f) with one k for the patch, and k close to 1 (the midpoint rule is
        // a few per cent off the exact integral on four faces).
        const double kA = speed[0] / g[0];
        for (Label i = 0; i < p.size; ++i)
            EXPECT_NEAR(speed[i] / g[i], kA, 1e-12 * kA) << toString(profile) << " face " << i;
        EXPECT_NEAR(kA / A, 1.0, 0.05) << toString(profile);
        // Symmetric about the arc centre, largest in the middle, every face below V_max·k.
        std::vector<double> sorted = speed;
        std::sort(sorted.begin(), sorted.end());
        EXPECT_NEAR(sorted[0], sorted[1], 1e-12 * kA);
        EXPECT_NEAR(sorted[2], sorted[3], 1e-12 * kA);
        EXPECT_LT(sorted[1], sorted[2]);
        EXPECT_LT(sorted[3], kA);
        // The flow rate is exactly the analytic one: A c_g D_jet.
        EXPECT_NEAR(flowRate(jet), jet.targetFlowRate(), 1e-14 * std::abs(jet.targetFlowRate()));
        EXPECT_NEAR(jet.targetFlowRate(), A * jetProfileMean(profile) * jet.arcLength(), 1e-15);
    }
}

TEST(JetCondition, SyntheticPairHasZeroNetFluxToRoundOff) {
    const PolyMesh& mesh = gridII();
    for (JetProfile profile : {JetProfile::parabolic, JetProfile::cosine})
        for (double A : {0.5, -1.234567, 3.0}) {
            const JetCondition jet1(mesh, mesh.findPatch("jet1"), jetSettings(1, A, profile));
            const JetCondition jet2(mesh, mesh.findPatch("jet2"), jetSettings(-1, A, profile));
            const double q1 = flowRate(jet1), q2 = flowRate(jet2);
            const double residual = std::abs(q1 + q2) / std::abs(q1);
            std::printf("%-9s A = %9.6f: Q1 = %.17g m^2/s, Q2 = %.17g m^2/s, |Q1 + Q2|/|Q1| = %.3g "
                        "(D_jet differ by %.3g relative)\n",
                        toString(profile).c_str(), A, q1, q2, residual,
                        jet1.arcLength() / jet2.arcLength() - 1.0);
            EXPECT_LT(residual, 1e-14) << toString(profile) << " A = " << A;
        }
}

TEST(JetCondition, NormalisedFlowRateFollowsPaperDefinition) {
    // Q* = U_jet D_jet / (Ū D), U_jet = Q / D_jet: for the parabolic profile (2/3) A R ω / (Ū D).
    const PolyMesh& mesh = gridII();
    const double A = 2.0, Ubar = 1.0, D = 0.1;
    const JetCondition jet(mesh, mesh.findPatch("jet1"), jetSettings(1, A));
    const double expected = 2.0 / 3.0 * A * 0.05 * degreesToRadians(10.0) / (Ubar * D);
    EXPECT_NEAR(normalisedFlowRate(jet, Ubar, D), jet.targetFlowRate() / (Ubar * D), 1e-15);
    EXPECT_NEAR(normalisedFlowRate(jet, Ubar, D), expected,
                1e-10 * expected);           // D_jet is rounded to 10 digits
    EXPECT_NEAR(expected / A, 0.0582, 1e-4); // the factor quoted in the header
}

TEST(JetCondition, ReadsAPatchEntryAndWritesWhatARestartNeeds) {
    const PolyMesh& mesh = gridII();
    const foam::Dict d = patchEntry("jet2", "        type syntheticJet;\n"
                                            "        profile cosine;\n"
                                            "        centre (0.2 0.2 0);\n"
                                            "        sign -1;\n"
                                            "        signal jet;\n"
                                            "        amplitude 0.25;\n"
                                            "        value uniform (0 0 0);\n");
    const std::unique_ptr<BoundaryCondition> bc = createCondition(mesh, "jet2", d);
    d.checkAllRead();
    auto* jet = dynamic_cast<JetCondition*>(bc.get());
    ASSERT_NE(jet, nullptr);
    EXPECT_EQ(jet->type(), "syntheticJet");
    EXPECT_EQ(jet->settings().profile, JetProfile::cosine);
    EXPECT_EQ(jet->settings().sign, -1);
    EXPECT_EQ(jet->signalName(), "jet");
    EXPECT_EQ(jet->control(), 0.25);

    // Defaults: parabolic, signal `jet`, amplitude 0 (closed).
    const foam::Dict minimal = patchEntry("jet1", "type syntheticJet; centre (0.2 0.2 0); sign 1;\n");
    const std::unique_ptr<BoundaryCondition> closed = createCondition(mesh, "jet1", minimal);
    minimal.checkAllRead();
    auto* jet1 = dynamic_cast<JetCondition*>(closed.get());
    ASSERT_NE(jet1, nullptr);
    EXPECT_EQ(jet1->settings().profile, JetProfile::parabolic);
    EXPECT_EQ(jet1->signalName(), "jet");
    EXPECT_EQ(jet1->refValue().norm(), 0.0);

    // Restart: an amplitude with all its digits, written and read back, gives the same faces bit for bit.
    jet->setControl(0.1 + 1.0 / 3.0);
    std::string body = "type syntheticJet;\n";
    for (const auto& [key, value] : jet->entries())
        body += key + " " + value + ";\n";
    const foam::Dict again = patchEntry("jet2", body);
    const std::unique_ptr<BoundaryCondition> restarted = createCondition(mesh, "jet2", again);
    again.checkAllRead();
    EXPECT_EQ(dynamic_cast<JetCondition&>(*restarted).control(), jet->control());
    EXPECT_TRUE((restarted->refValue().array() == jet->refValue().array()).all());
}

TEST(JetCondition, WrittenTimeFolderRestartsExactly) {
    // 0/U with the jets open, read, amplitude changed (as the controller does), written as a
    // time folder and read back: the amplitude and every face velocity come back bit for bit.
    const PolyMesh& mesh = gridII();
    const std::filesystem::path dir = std::filesystem::path(DFDRL_BINARY_DIR) / "tests" / "jetRestart";
    std::filesystem::create_directories(dir);
    {
        std::ofstream out(dir / "U0");
        out << "FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
               "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\nboundaryField\n{\n"
               "    inlet { type parabolicInlet; Um 1.5; }\n    outlet { type zeroGradient; }\n"
               "    walls { type noSlip; }\n    cylinder { type noSlip; }\n"
               "    jet1 { type syntheticJet; centre (0.2 0.2 0); sign 1; }\n"
               "    jet2 { type syntheticJet; centre (0.2 0.2 0); sign -1; }\n"
               "    frontAndBack { type empty; }\n}\n";
    }
    VolField U = readVolField(dir / "U0", "U", mesh, 3, velocityDimensions);
    ASSERT_EQ(setControlSignal(U, "jet", 0.1 + 1.0 / 3.0), 2);
    U.updateBoundary(0.0);
    writeVolField(U, dir / "U", "0.125");
    const VolField again = readVolField(dir / "U", "U", mesh, 3, velocityDimensions);
    for (const char* name : {"jet1", "jet2"}) {
        const Label patch = mesh.findPatch(name);
        const auto& a = dynamic_cast<const JetCondition&>(*U.condition(patch));
        const auto& b = dynamic_cast<const JetCondition&>(*again.condition(patch));
        EXPECT_EQ(b.control(), a.control()) << name;
        EXPECT_EQ(b.settings().sign, a.settings().sign) << name;
        EXPECT_TRUE((b.refValue().array() == a.refValue().array()).all()) << name;
    }
}

TEST(JetCondition, DocumentedExampleParses) {
    // The example entries of docs/case-format.md, as written there.
    std::ifstream in(std::filesystem::path(DFDRL_SOURCE_DIR) / "docs" / "case-format.md");
    ASSERT_TRUE(in.good());
    std::string line, entries;
    while (std::getline(in, line))
        if (line.rfind("jet", 0) == 0 && contains(line, "type syntheticJet;"))
            entries += line + "\n";
    ASSERT_FALSE(entries.empty());
    const foam::Dict d = foam::Dict::parse("boundaryField\n{\n" + entries + "}\n", "docs/case-format.md");
    const PolyMesh& mesh = gridII();
    const foam::Dict bf = d.subDict("boundaryField");
    std::vector<std::unique_ptr<BoundaryCondition>> jets;
    for (const std::string& name : bf.keys())
        jets.push_back(createCondition(mesh, name, bf.subDict(name)));
    d.checkAllRead();
    ASSERT_EQ(jets.size(), 2u);
    for (auto& j : jets)
        dynamic_cast<JetCondition&>(*j).setControl(1.0);
    const double q1 = flowRate(dynamic_cast<JetCondition&>(*jets[0]));
    const double q2 = flowRate(dynamic_cast<JetCondition&>(*jets[1]));
    EXPECT_GT(q1, 0.0);
    EXPECT_LT(std::abs(q1 + q2), 1e-14 * q1);
}

TEST(JetCondition, BadInputNamesFileLineAndKey) {
    const PolyMesh& mesh = gridII();
    const std::string unknownProfile = errorOf([&] {
        createCondition(
            mesh, "jet1",
            patchEntry("jet1", "type syntheticJet;\nprofile tophat;\ncentre (0.2 0.2 0);\nsign 1;\n"));
    });
    EXPECT_TRUE(contains(unknownProfile, "0/U:6:boundaryField.jet1.profile")) << unknownProfile;
    EXPECT_TRUE(contains(unknownProfile, "tophat")) << unknownProfile;
    EXPECT_TRUE(contains(unknownProfile, "cosine, parabolic")) << unknownProfile;

    for (const char* sign : {"0.5", "0", "2", "-1.5"}) {
        const std::string badSign = errorOf([&] {
            createCondition(mesh, "jet1",
                            patchEntry("jet1", std::string("type syntheticJet;\ncentre (0.2 0.2 0);\nsign ") +
                                                   sign + ";\n"));
        });
        EXPECT_TRUE(contains(badSign, "0/U:7:boundaryField.jet1.sign")) << badSign;
        EXPECT_TRUE(contains(badSign, "1 or -1")) << badSign;
    }

    const std::string missingCentre =
        errorOf([&] { createCondition(mesh, "jet1", patchEntry("jet1", "type syntheticJet;\nsign 1;\n")); });
    EXPECT_TRUE(contains(missingCentre, "centre")) << missingCentre;

    // Not on a circle about the centre: a wrong centre, and a straight patch (the inlet).
    const std::string offCentre = errorOf([&] {
        createCondition(mesh, "jet1",
                        patchEntry("jet1", "type syntheticJet;\ncentre (0.25 0.2 0);\nsign 1;\n"));
    });
    EXPECT_TRUE(contains(offCentre, "0/U:6:boundaryField.jet1.centre")) << offCentre;
    EXPECT_TRUE(contains(offCentre, "not an arc of a circle")) << offCentre;
    const std::string straight = errorOf([&] {
        createCondition(mesh, "inlet",
                        patchEntry("inlet", "type syntheticJet;\ncentre (0.2 0.2 0);\nsign 1;\n"));
    });
    EXPECT_TRUE(contains(straight, "'inlet' is not an arc of a circle")) << straight;

    const std::string scalar = errorOf([&] {
        createCondition(mesh, "jet1",
                        patchEntry("jet1", "type syntheticJet;\ncentre (0.2 0.2 0);\nsign 1;\n"), 1);
    });
    EXPECT_TRUE(contains(scalar, "vector fields only")) << scalar;

    const foam::Dict typo =
        patchEntry("jet1", "type syntheticJet;\ncentre (0.2 0.2 0);\nsign 1;\namplitdue 1;\n");
    createCondition(mesh, "jet1", typo);
    EXPECT_THROW(typo.checkAllRead(), InputError);
}

TEST(JetCondition, ControlHandleIsPerField) {
    // Two flows side by side: setting one field's signal leaves the other's jets alone.
    const PolyMesh& mesh = gridII();
    VolField Ua("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0}), Ub("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    for (VolField* U : {&Ua, &Ub}) {
        U->setCondition(mesh.findPatch("jet1"),
                        std::make_unique<JetCondition>(mesh, mesh.findPatch("jet1"), jetSettings(1, 0.0)));
        U->setCondition(mesh.findPatch("jet2"),
                        std::make_unique<JetCondition>(mesh, mesh.findPatch("jet2"), jetSettings(-1, 0.0)));
        U->setCondition(mesh.findPatch("cylinder"),
                        std::make_unique<NoSlipCondition>(mesh, mesh.findPatch("cylinder")));
    }
    EXPECT_EQ(controlledConditions(Ua).size(), 2u);
    EXPECT_EQ(setControlSignal(Ua, "jet", 0.7), 2);
    EXPECT_EQ(setControlSignal(Ua, "jets", 0.7), 0); // a misspelt signal reaches nothing
    for (ControlledCondition* c : controlledConditions(Ua, "jet"))
        EXPECT_EQ(c->control(), 0.7);
    for (ControlledCondition* c : controlledConditions(Ub, "jet"))
        EXPECT_EQ(c->control(), 0.0);
    const auto& jet1 = dynamic_cast<const JetCondition&>(*Ua.condition(mesh.findPatch("jet1")));
    EXPECT_NEAR(flowRate(jet1), jet1.targetFlowRate(), 1e-14 * jet1.targetFlowRate());
    EXPECT_GT(jet1.targetFlowRate(), 0.0);
}

namespace {

// The channel flow of tests/solvers/PoiseuilleTest.cpp on the cylinder mesh, the jets either
// closed (noSlip) or synthetic jets at amplitude A; returns the continuity errors of the steps.
std::vector<double> runCylinder(const PolyMesh& mesh, bool jets, double A, int nSteps) {
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    for (Label i = 0; i < static_cast<Label>(mesh.patches().size()); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (patch.type == "empty")
            continue;
        if (patch.name == "inlet")
            U.setCondition(i, std::make_unique<ParabolicInletCondition>(mesh, i, 1.5));
        else if (patch.name == "outlet")
            U.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 3));
        else if (jets && (patch.name == "jet1" || patch.name == "jet2"))
            U.setCondition(
                i, std::make_unique<JetCondition>(mesh, i, jetSettings(patch.name == "jet1" ? 1 : -1, 0.0)));
        else
            U.setCondition(i, std::make_unique<NoSlipCondition>(mesh, i));
        if (patch.name == "outlet")
            p.setCondition(i, std::make_unique<FixedValueCondition>(mesh, i, Eigen::MatrixXd::Zero(1, 1)));
        else
            p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    if (jets) {
        EXPECT_EQ(setControlSignal(U, "jet", A), 2);
    }
    IncompressibleFlowSettings settings;
    settings.nu = 1e-3;
    Time time(5e-4);
    IncompressibleFlow flow(mesh, time, std::move(U), std::move(p), settings);
    flow.initialiseFluxes();
    std::vector<double> errors;
    for (int n = 0; n < nSteps; ++n)
        errors.push_back(flow.advance().continuityError); // throws DivergenceError on NaN or runaway Courant
    EXPECT_TRUE(flow.U().cells().allFinite());
    if (jets) { // the jets really blow and suck in the solution, with no net volume flux
        auto blown = [&](const char* name) {
            const Patch& j = mesh.patches()[mesh.findPatch(name)];
            double q = 0.0;
            for (Label f = j.start; f < j.end(); ++f)
                q -= flow.phi()[f];
            return q;
        };
        const double q1 = blown("jet1"), q2 = blown("jet2");
        EXPECT_GT(q1, 0.0);
        EXPECT_LT(std::abs(q1 + q2), 1e-14 * q1) << "solver fluxes " << q1 << " and " << q2;
    }
    return errors;
}

} // namespace

TEST(JetCondition, ShortRunWithJetsStaysDivergenceFree) {
    const PolyMesh mesh = buildCylinderChannelMesh(cylinderChannelPreset("coarse"));
    const std::vector<double> closed = runCylinder(mesh, false, 0.0, 50);
    const std::vector<double> blowing = runCylinder(mesh, true, 0.5, 50);
    for (std::size_t n : {0ul, 1ul, 9ul, 49ul})
        std::printf("step %2zu continuity error: jets closed %.3e, jets at 0.5 m/s %.3e\n", n + 1, closed[n],
                    blowing[n]);
    // The jets add no continuity error of their own: the projection leaves every step's fluxes
    // divergence-free to round-off (|Σφ| Δt/V ≈ 1e-16), with the jets blowing as with them closed.
    for (std::size_t n = 0; n < closed.size(); ++n) {
        EXPECT_LT(closed[n], 1e-13) << "step " << n + 1;
        EXPECT_LT(blowing[n], 1e-13) << "step " << n + 1;
    }
}
