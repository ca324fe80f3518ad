// The jets as a controller drives them: the smoothing law, clipping, zero net mass flux, the
// action timing, and controlProperties errors.
#include <gtest/gtest.h>

#include "PlantCase.hpp"
#include "run/FlowCase.hpp"
#include "control/JetActuator.hpp"
#include "control/JetControl.hpp"
#include "mesh/Azimuth.hpp"

using namespace dfdrl;
namespace fs = std::filesystem;

namespace {

const fs::path& freshCase() {
    static const fs::path dir = test::copyOfCoarseTutorial("fresh");
    return dir;
}

double netFlowRate(const IncompressibleFlow& flow, const JetActuator& jets) {
    const PolyMesh& mesh = flow.mesh();
    double q = 0.0;
    for (const JetCondition* jet : jets.jets()) {
        const Patch& patch = mesh.patches()[jet->patchIndex()];
        q += jetFlowRate(mesh, jet->patchIndex(),
                         flow.U().boundary().middleRows(patch.start - mesh.nInternalFaces(), patch.size));
    }
    return q;
}

} // namespace

TEST(JetActuator, AmplitudeRelaxesTowardsTheActionAtEveryStep) {
    FlowCase flowCase(freshCase());
    ActuationSettings s;
    s.smoothing = 0.1;
    JetActuator jets(flowCase.flow(), s);
    ASSERT_EQ(jets.jets().size(), 2u);
    jets.setAction(1.2);
    double expected = 0.0;
    for (int k = 0; k < 30; ++k) {
        jets.advance();
        expected += 0.1 * (1.2 - expected);
        ASSERT_DOUBLE_EQ(jets.amplitude(), expected);
        for (const JetCondition* jet : jets.jets())
            ASSERT_DOUBLE_EQ(jet->control(), expected);
    }
    EXPECT_NEAR(jets.amplitude(), 1.2 * (1.0 - std::pow(0.9, 30)), 1e-12);
}

TEST(JetActuator, ActionIsClippedToTheMaximumAmplitude) {
    FlowCase flowCase(freshCase());
    JetActuator jets(flowCase.flow(), ActuationSettings{});
    jets.setAction(7.0);
    EXPECT_EQ(jets.action(), 1.5);
    jets.setAction(-2.0);
    EXPECT_EQ(jets.action(), -1.5);
    jets.setAction(0.3);
    EXPECT_EQ(jets.action(), 0.3);
}

TEST(JetActuator, PairBlowsWhatItSucksInTheBoundaryValuesOfU) {
    FlowCase flowCase(freshCase());
    JetActuator jets(flowCase.flow(), ActuationSettings{});
    jets.reset(1.5);
    const PolyMesh& mesh = flowCase.mesh();
    const JetCondition& jet1 = *jets.jets()[0];
    const Patch& patch = mesh.patches()[jet1.patchIndex()];
    const double q1 = jetFlowRate(mesh, jet1.patchIndex(),
                                  flowCase.flow().U().boundary().middleRows(patch.start - mesh.nInternalFaces(), patch.size));
    EXPECT_NEAR(q1, jet1.targetFlowRate(), 1e-15);
    EXPECT_GT(q1, 0.0);
    EXPECT_LE(std::abs(netFlowRate(flowCase.flow(), jets)), 1e-16 * std::abs(q1) * 10);
    // Q* of the paper's case: (2/3) V R ω / (Ū D) = 0.0582 V
    EXPECT_NEAR(jets.normalisedFlowRate(1.0, 0.1), 1.5 * 2.0 / 3.0 * 0.05 * degreesToRadians(10.0) / 0.1, 1e-9);
}

TEST(JetActuator, ActionIntervalMustBeWholeTimeSteps) {
    ActuationSettings s;
    EXPECT_EQ(s.stepsPerAction(5e-4), 50);
    s.actionInterval = 0.0125;
    EXPECT_EQ(s.stepsPerAction(5e-4), 25);
    s.actionInterval = 0.0251;
    EXPECT_THROW(s.stepsPerAction(5e-4), InputError);
    s.actionInterval = 1e-4;
    EXPECT_THROW(s.stepsPerAction(5e-4), InputError);
}

TEST(JetActuator, NoJetFollowingTheSignalIsAnError) {
    FlowCase flowCase(freshCase());
    ActuationSettings s;
    s.signal = "jets";
    try {
        s.signalLocation = SourceLocation{"constant/controlProperties", 3, "actuation.signal"};
        JetActuator jets(flowCase.flow(), s);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'jets'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("controlProperties"), std::string::npos) << e.what();
    }
}

namespace {
std::string controlError(const std::string& text) {
    const fs::path dir = test::copyOfCoarseTutorial("controlError");
    std::ofstream(dir / "constant/controlProperties") << text;
    FlowCase flowCase(dir);
    try {
        JetControl::read(flowCase);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(JetControl, BadControlPropertiesNameFileLineAndKey) {
    std::string e = controlError("controller:\n  type: sinus\n  amplitude: 1\n");
    EXPECT_NE(e.find("controlProperties:2"), std::string::npos) << e;
    EXPECT_NE(e.find("sinusoid"), std::string::npos) << e;

    e = controlError("controller:\n  type: constant\n  amplitud: 1\n");
    EXPECT_NE(e.find("amplitude"), std::string::npos) << e;

    e = controlError("actuation:\n  smoothing: 1.5\ncontroller:\n  type: constant\n  amplitude: 1\n");
    EXPECT_NE(e.find("controlProperties:2"), std::string::npos) << e;
    EXPECT_NE(e.find("smoothing"), std::string::npos) << e;

    e = controlError("actuation:\n  actionInterval: 0.0251\ncontroller:\n  type: constant\n  amplitude: 1\n");
    EXPECT_NE(e.find("whole number"), std::string::npos) << e;
}

TEST(JetControl, NoneLeavesTheJetsAlone) {
    const fs::path dir = test::copyOfCoarseTutorial("controlNone");
    FlowCase flowCase(dir);
    EXPECT_EQ(JetControl::read(flowCase), nullptr);
}
