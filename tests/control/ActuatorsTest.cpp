// The actuators as a controller drives them: the smoothing law, clipping, the jets' zero net mass
// flux, several actuators each taking its own component, the action timing, reading the
// `actuation` and `actuators` forms of controlProperties and their errors, and the open-loop laws'
// numbers per component.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"
#include "PlantCase.hpp"
#include "control/Actuators.hpp"
#include "control/FlowControl.hpp"
#include "finiteVolume/JetCondition.hpp"
#include "mesh/Azimuth.hpp"
#include "run/FlowCase.hpp"

using namespace dfdrl;
using dfdrl::test::contains;
using dfdrl::test::errorOf;
namespace fs = std::filesystem;

namespace {

const fs::path& freshCase() {
    static const fs::path dir = test::copyOfCoarseTutorial("fresh");
    return dir;
}

/// The fresh case with its cylinder wall a rotatingWallVelocity (signal omega) besides the jets.
const fs::path& rotatingCase() {
    static const fs::path dir = [] {
        const fs::path d = test::copyOfCoarseTutorial("rotating");
        test::makeCylinderRotate(d / "0/U");
        return d;
    }();
    return dir;
}

const JetCondition& jet(const FlowCase& flowCase, const std::string& patch) {
    return dynamic_cast<const JetCondition&>(
        *flowCase.flow().U().condition(flowCase.mesh().findPatch(patch)));
}

/// The jets' net flow rate per unit depth from the boundary values of U.
double netFlowRate(const FlowCase& flowCase) {
    const PolyMesh& mesh = flowCase.mesh();
    double q = 0.0;
    for (const char* name : {"jet1", "jet2"}) {
        const Patch& patch = mesh.patches()[mesh.findPatch(name)];
        q += jetFlowRate(
            mesh, mesh.findPatch(name),
            flowCase.flow().U().boundary().middleRows(patch.start - mesh.nInternalFaces(), patch.size));
    }
    return q;
}

ActuationSettings settingsFrom(const std::string& text) {
    const Dictionary d = Dictionary::fromString(text, "constant/controlProperties");
    const ActuationSettings s = ActuationSettings::read(d);
    d.ignore("controller"); // what the other readers of the file read
    d.checkAllRead();
    return s;
}

const char* twoActuators = "actuators:\n"
                           "  - name: jets\n"
                           "    signal: jet\n"
                           "    maxAmplitude: 1.5\n"
                           "  - name: rotation\n"
                           "    signal: omega\n"
                           "    maxAmplitude: 20\n"
                           "    smoothing: 1\n"
                           "actionInterval: 0.0125\n";

} // namespace

TEST(Actuators, AmplitudeRelaxesTowardsTheActionAtEveryStep) {
    FlowCase flowCase(freshCase());
    Actuators actuators(flowCase.flow(), ActuationSettings{});
    ASSERT_EQ(actuators.size(), 1);
    EXPECT_EQ(actuators[0].patches(), (std::vector<std::string>{"jet1", "jet2"}));
    EXPECT_EQ(actuators[0].conditionType(), "syntheticJet");
    actuators.setAction(Eigen::VectorXd::Constant(1, 1.2));
    double expected = 0.0;
    for (int k = 0; k < 30; ++k) {
        actuators.advance();
        expected += 0.1 * (1.2 - expected);
        ASSERT_DOUBLE_EQ(actuators[0].amplitude(), expected);
        for (const char* name : {"jet1", "jet2"})
            ASSERT_DOUBLE_EQ(jet(flowCase, name).control(), expected);
    }
    EXPECT_NEAR(actuators[0].amplitude(), 1.2 * (1.0 - std::pow(0.9, 30)), 1e-12);
}

TEST(Actuators, ActionIsClippedToTheMaximumAmplitude) {
    FlowCase flowCase(freshCase());
    Actuators actuators(flowCase.flow(), ActuationSettings{});
    for (const auto& [action, clipped] : {std::pair{7.0, 1.5}, {-2.0, -1.5}, {0.3, 0.3}}) {
        actuators.setAction(Eigen::VectorXd::Constant(1, action));
        EXPECT_EQ(actuators.action()[0], clipped);
    }
}

TEST(Actuators, JetPairBlowsWhatItSucksInTheBoundaryValuesOfU) {
    FlowCase flowCase(freshCase());
    Actuators actuators(flowCase.flow(), ActuationSettings{});
    actuators.reset(Eigen::VectorXd::Constant(1, 1.5));
    const PolyMesh& mesh = flowCase.mesh();
    const JetCondition& jet1 = jet(flowCase, "jet1");
    const Patch& patch = mesh.patches()[jet1.patchIndex()];
    const double q1 = jetFlowRate(
        mesh, jet1.patchIndex(),
        flowCase.flow().U().boundary().middleRows(patch.start - mesh.nInternalFaces(), patch.size));
    EXPECT_NEAR(q1, jet1.targetFlowRate(), 1e-15);
    EXPECT_GT(q1, 0.0);
    EXPECT_LE(std::abs(netFlowRate(flowCase)), 1e-16 * std::abs(q1) * 10);
    // Q* of the paper's case: (2/3) V R ω / (Ū D) = 0.0582 V
    const ControlReport q = actuators[0].report(1.0, 0.1);
    EXPECT_EQ(q.name, "Qstar");
    EXPECT_NEAR(q.value, 1.5 * 2.0 / 3.0 * 0.05 * degreesToRadians(10.0) / 0.1, 1e-9);
}

TEST(Actuators, EachActuatorDrivesItsOwnConditionsWithItsOwnSettings) {
    FlowCase flowCase(rotatingCase());
    Actuators actuators(flowCase.flow(), settingsFrom(twoActuators));
    ASSERT_EQ(actuators.size(), 2);
    EXPECT_EQ(actuators[1].patches(), std::vector<std::string>{"cylinder"});
    EXPECT_EQ(actuators[1].conditionType(), "rotatingWallVelocity");
    const BoundaryCondition& wall = *flowCase.flow().U().condition(flowCase.mesh().findPatch("cylinder"));
    // The rotation alone: the jets stay closed, the wall turns at once (smoothing 1), clipped to 20.
    actuators.setAction(Eigen::Vector2d(0.0, 25.0));
    actuators.advance();
    EXPECT_EQ(actuators.amplitudes(), Eigen::Vector2d(0.0, 20.0));
    EXPECT_EQ(jet(flowCase, "jet1").control(), 0.0);
    EXPECT_TRUE((jet(flowCase, "jet1").refValue().array() == 0.0).all());
    EXPECT_EQ(dynamic_cast<const ControlledCondition&>(wall).control(), 20.0);
    const Patch& cylinder = flowCase.mesh().patches()[wall.patchIndex()];
    Label top = 0;
    for (Label i = 0; i < cylinder.size; ++i)
        if (flowCase.mesh().faceCentres()[cylinder.start + i].y() >
            flowCase.mesh().faceCentres()[cylinder.start + top].y())
            top = i;
    EXPECT_LT(wall.refValue()(top, 0), 0.0) << "the top of the cylinder moves upstream for ω > 0";
    // The boundary values of U follow at once (the first step sees them).
    EXPECT_TRUE(flowCase.flow().U().boundary().middleRows(cylinder.start - flowCase.mesh().nInternalFaces(),
                                                          cylinder.size) == wall.refValue());
    // The jets alone: they relax at their own rate, the wall keeps its last value.
    actuators.setAction(Eigen::Vector2d(1.0, 20.0));
    actuators.advance();
    EXPECT_EQ(actuators.amplitudes(), Eigen::Vector2d(0.1, 20.0));
    EXPECT_EQ(jet(flowCase, "jet2").control(), 0.1);

    std::map<std::string, double> info;
    actuators.addInfo(info, 1.0, 0.1);
    EXPECT_EQ(info.size(), 4u);
    EXPECT_EQ(info.at("amplitude_jets"), 0.1);
    EXPECT_EQ(info.at("Qstar_jets"), actuators[0].report(1.0, 0.1).value);
    EXPECT_EQ(info.at("amplitude_rotation"), 20.0);
    EXPECT_EQ(info.at("omega_rotation"), 20.0);
}

TEST(Actuators, NoConditionFollowingTheSignalIsAnError) {
    FlowCase flowCase(freshCase());
    ActuationSettings s;
    s.actuators.front().signal = "jets";
    s.actuators.front().signalLocation = SourceLocation{"constant/controlProperties", 3, "actuation.signal"};
    const std::string e = errorOf([&] { Actuators actuators(flowCase.flow(), s); });
    EXPECT_TRUE(
        contains(e, "constant/controlProperties:3:actuation.signal: no controlled condition of U follows the "
                    "signal 'jets'"));
    EXPECT_TRUE(contains(e, "U's follow 'jet' (syntheticJet jet1), 'jet' (syntheticJet jet2)"));
}

TEST(Actuators, ConditionsOfTwoTypesOnOneSignalAreAnError) {
    const fs::path dir = test::copyOfCoarseTutorial("twoTypes");
    test::makeCylinderRotate(dir / "0/U");
    test::substituteInFile(dir / "0/U", "signal omega;", "signal jet;");
    FlowCase flowCase(dir);
    const std::string e = errorOf([&] { Actuators actuators(flowCase.flow(), ActuationSettings{}); });
    EXPECT_TRUE(contains(e, "conditions of two types follow the signal 'jet' (rotatingWallVelocity cylinder, "
                            "syntheticJet jet1)"));
}

TEST(ActuationSettings, ActionIntervalMustBeWholeTimeSteps) {
    ActuationSettings s;
    EXPECT_EQ(s.stepsPerAction(5e-4), 50);
    s.actionInterval = 0.0125;
    EXPECT_EQ(s.stepsPerAction(5e-4), 25);
    s.actionInterval = 0.0251;
    EXPECT_THROW(s.stepsPerAction(5e-4), InputError);
    s.actionInterval = 1e-4;
    EXPECT_THROW(s.stepsPerAction(5e-4), InputError);
}

TEST(ActuationSettings, TheSingleFormIsAListOfOneActuatorNamedAfterItsSignal) {
    for (const std::string text : {"", "actuation: {}\n"}) {
        const ActuationSettings s = settingsFrom(text + "controller: {type: none}\n");
        ASSERT_EQ(s.actionSize(), 1) << text;
        EXPECT_EQ(s.actuators[0].name, "jet");
        EXPECT_EQ(s.actuators[0].signal, "jet");
        EXPECT_EQ(s.actuators[0].maxAmplitude, 1.5);
        EXPECT_EQ(s.actuators[0].smoothing, 0.1);
        EXPECT_EQ(s.actionInterval, 0.025);
    }
    const ActuationSettings s = settingsFrom(
        "actuation:\n  signal: blow\n  maxAmplitude: 2\n  smoothing: 0.5\n  actionInterval: 0.0125\n");
    ASSERT_EQ(s.actionSize(), 1);
    EXPECT_EQ(s.actuators[0].name, "blow");
    EXPECT_EQ(s.actuators[0].signal, "blow");
    EXPECT_EQ(s.actuators[0].signalLocation.str(), "constant/controlProperties:2:actuation.signal");
    EXPECT_EQ(s.maxAmplitudes(), Eigen::VectorXd::Constant(1, 2.0));
    EXPECT_EQ(s.actuators[0].smoothing, 0.5);
    EXPECT_EQ(s.actionInterval, 0.0125);
}

TEST(ActuationSettings, AListReadsEveryActuatorInOrder) {
    const ActuationSettings s = settingsFrom(twoActuators);
    ASSERT_EQ(s.actionSize(), 2);
    EXPECT_EQ(s.actuators[0].name, "jets");
    EXPECT_EQ(s.actuators[0].smoothing, 0.1);
    EXPECT_EQ(s.actuators[1].name, "rotation");
    EXPECT_EQ(s.actuators[1].signal, "omega");
    EXPECT_EQ(s.actuators[1].signalLocation.str(), "constant/controlProperties:6:actuators[1].signal");
    EXPECT_EQ(s.actuators[1].smoothing, 1.0);
    EXPECT_EQ(s.maxAmplitudes(), Eigen::Vector2d(1.5, 20.0));
    EXPECT_EQ(s.actionInterval, 0.0125);
    EXPECT_EQ(s.intervalLocation.str(), "constant/controlProperties:9:actionInterval");
}

TEST(ActuationSettings, BadListsNameFileLineAndKey) {
    const auto error = [](const std::string& text) { return errorOf([&] { settingsFrom(text); }); };
    const std::string jets = "  - name: jets\n    signal: jet\n    maxAmplitude: 1.5\n";
    EXPECT_TRUE(
        contains(error("actuators: []\n"),
                 "controlProperties:1:actuators: the list is empty: an action needs at least one actuator"));
    EXPECT_TRUE(contains(error("actuators:\n" + jets + "    smoothin: 0.5\n"),
                         "controlProperties:5:actuators[0].smoothin: unknown key 'smoothin' (did you mean "
                         "'smoothing'?)"));
    EXPECT_TRUE(
        contains(error("actuators:\n" + jets + "  - name: jets\n    signal: omega\n    maxAmplitude: 1\n"),
                 "controlProperties:5:actuators[1].name: actuator 1 is named 'jets' too (line 2): names "
                 "must be unique"));
    EXPECT_TRUE(
        contains(error("actuators:\n" + jets + "  - name: more\n    signal: jet\n    maxAmplitude: 1\n"),
                 "controlProperties:6:actuators[1].signal: actuator 'jets' drives the signal 'jet' already "
                 "(line 3): one actuator per signal"));
    EXPECT_TRUE(
        contains(error("actuators:\n  - name: jets\n    signal: jet\n"),
                 "controlProperties:2:actuators[0].maxAmplitude: required key 'maxAmplitude' is missing"));
    EXPECT_TRUE(
        contains(error("actuators:\n  - jets\n"), "controlProperties:2:actuators[0]: expected a dictionary"));
    EXPECT_TRUE(
        contains(error("actuation: {}\nactuators:\n" + jets),
                 "controlProperties:2:actuators: give either `actuation` (one actuator) or `actuators` (a "
                 "list), not both"));
    EXPECT_TRUE(contains(error("actuation: {}\nactionInterval: 0.025\n"),
                         "controlProperties:2:actionInterval: with `actuation` the interval is "
                         "actuation.actionInterval"));
    EXPECT_TRUE(contains(error("actuators:\n" + jets + "    actionInterval: 0.025\n"),
                         "controlProperties:5:actuators[0].actionInterval: unknown key 'actionInterval'"));
    EXPECT_TRUE(contains(error("actuators:\n" + jets + "    maxAmplitude: -1\n"), "maxAmplitude"));
}

namespace {
/// The ```yaml blocks of a documentation file, in order.
std::vector<std::string> yamlBlocks(const fs::path& file) {
    std::istringstream in(test::readFile(file));
    std::vector<std::string> blocks;
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (!inside && line == "```yaml")
            blocks.emplace_back();
        else if (line.rfind("```", 0) == 0)
            inside = false;
        else if (inside)
            blocks.back() += line + "\n";
        inside = inside || line == "```yaml";
    }
    return blocks;
}
} // namespace

TEST(ActuationSettings, DocumentedExamplesParse) {
    // docs/control.md's two forms and its sinusoid for two actuators, on the case they are written for.
    const std::vector<std::string> blocks = yamlBlocks(fs::path(DFDRL_SOURCE_DIR) / "docs/control.md");
    const auto starting = [&](const std::string& key) {
        const auto b = std::find_if(blocks.begin(), blocks.end(),
                                    [&](const std::string& t) { return t.rfind(key, 0) == 0; });
        EXPECT_NE(b, blocks.end()) << key;
        return b == blocks.end() ? std::string() : *b;
    };
    EXPECT_EQ(settingsFrom(starting("actuation:")).actionSize(), 1);
    const std::string actuators = starting("actuators:");
    EXPECT_EQ(settingsFrom(actuators).maxAmplitudes(), Eigen::Vector2d(1.5, 20.0));
    const fs::path dir = test::copyOfCoarseTutorial("documented");
    test::makeCylinderRotate(dir / "0/U");
    std::ofstream(dir / "constant/controlProperties") << actuators << starting("controller:");
    FlowCase flowCase(dir);
    const std::unique_ptr<FlowControl> control = FlowControl::read(flowCase);
    control->beforeStep();
    EXPECT_EQ(control->actuators().action(), Eigen::Vector2d(0.0, 10.0)); // amplitude · sin(phase) at t = 0
}

namespace {
std::string controlError(const std::string& text) {
    const fs::path dir = test::copyOfCoarseTutorial("controlError");
    std::ofstream(dir / "constant/controlProperties") << text;
    FlowCase flowCase(dir);
    return errorOf([&] { FlowControl::read(flowCase); });
}
} // namespace

TEST(FlowControl, BadControlPropertiesNameFileLineAndKey) {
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

    e = controlError(std::string(twoActuators) + "controller:\n  type: constant\n  amplitude: 1\n");
    EXPECT_TRUE(contains(e,
                         "controlProperties:6:actuators[1].signal: no controlled condition of U follows the "
                         "signal 'omega'"));
}

TEST(FlowControl, NoneLeavesTheActuatorsAlone) {
    const fs::path dir = test::copyOfCoarseTutorial("controlNone");
    FlowCase flowCase(dir);
    EXPECT_EQ(FlowControl::read(flowCase), nullptr);
    // Their settings may stay for the next controlled run, even where they would not fit this case.
    std::ofstream(dir / "constant/controlProperties") << twoActuators << "controller:\n  type: none\n";
    EXPECT_EQ(FlowControl::read(flowCase), nullptr);
}

namespace {
/// The first action of controller `law` on the rotating case's two actuators.
Eigen::VectorXd firstAction(const std::string& law) {
    const fs::path dir = test::copyOfCoarseTutorial("law");
    test::makeCylinderRotate(dir / "0/U");
    std::ofstream(dir / "constant/controlProperties") << twoActuators << "controller:\n" << law;
    FlowCase flowCase(dir);
    const std::unique_ptr<FlowControl> control = FlowControl::read(flowCase);
    control->beforeStep();
    return control->actuators().action();
}
} // namespace

TEST(ControlLaw, NumbersAreOneForAllOrOnePerActuator) {
    EXPECT_EQ(firstAction("  type: constant\n  amplitude: 0.5\n"), Eigen::Vector2d(0.5, 0.5));
    EXPECT_EQ(firstAction("  type: constant\n  amplitude: [0.5, -12]\n"), Eigen::Vector2d(0.5, -12.0));
    // t = 0: offset + amplitude sin(phase)
    const Eigen::VectorXd a = firstAction(
        "  type: sinusoid\n  amplitude: [1, 10]\n  frequency: 3\n  phase: [0, 90]\n  offset: [0.2, 0]\n");
    EXPECT_EQ(a[0], 0.2);
    EXPECT_EQ(a[1], 10.0);
    EXPECT_TRUE(
        contains(errorOf([] { firstAction("  type: constant\n  amplitude: [0.5, 1, 2]\n"); }),
                 "controlProperties:12:controller.amplitude: 3 values for an action of 2 components: give "
                 "one per actuator, or one number for all"));
    EXPECT_TRUE(
        contains(errorOf([] { firstAction("  type: sinusoid\n  amplitude: 1\n  frequency: [3, -1]\n"); }),
                 "controlProperties:13:controller.frequency: value -1 is outside the allowed range"));
}
