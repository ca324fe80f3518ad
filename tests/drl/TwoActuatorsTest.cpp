// Two actuators on the developed coarse flow: the paper's jets and the cylinder wall turning about
// its axis (rotatingWallVelocity), an action of two components.  At rest the turning wall is the
// paper's case to the last bit; each actuator answers its own component; the rotation lifts the
// cylinder as the Magnus effect says; dfTrain trains a policy of two actions that dfEval runs.
#include <gtest/gtest.h>

#include "../control/PlantCase.hpp"
#include "drl/FlowControlEnvironment.hpp"
#include "postProcessing/ForceHistory.hpp"
#include "rl/Checkpoint.hpp"

#include <regex>

using namespace dfdrl;
using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

/// The developed case with its cylinder wall turning (at rest in the stored state) and both actuators.
fs::path twoActuatorCase(const std::string& name) {
    const fs::path dir = copyOfDevelopedCase(name);
    makeCylinderRotate(dir / "0/U");
    makeCylinderRotate(dir / "4/U");
    replaceActuation(dir, jetsAndRotation);
    return dir;
}

struct Episode {
    std::vector<rl::StepResult> steps;
    double meanCl = 0.0, meanCd = 0.0;
};

Episode episode(FlowControlEnvironment& env, const Eigen::VectorXd& action, int actions) {
    Episode e;
    env.reset();
    for (int k = 0; k < actions; ++k) {
        e.steps.push_back(env.step(action));
        e.meanCl += e.steps.back().info.at("Cl") / actions;
        e.meanCd += e.steps.back().info.at("Cd") / actions;
    }
    return e;
}

} // namespace

TEST(TwoActuators, AtRestTheTurningWallIsThePapersCaseBitForBit) {
    // ω = 0 on a rotatingWallVelocity wall is the noSlip wall: the jets' episode is the same to the last bit.
    FlowControlEnvironment two(twoActuatorCase("atRest"));
    FlowControlEnvironment jets(copyOfDevelopedCase("atRestJets"));
    EXPECT_EQ(two.actionSize(), 2);
    EXPECT_EQ(two.actionScale(), Eigen::Vector2d(1.5, 20.0));
    EXPECT_EQ(two.baselineDrag(), jets.baselineDrag());
    EXPECT_TRUE(two.reset() == jets.reset());
    for (double a : {0.9, -0.6, 0.3}) {
        const rl::StepResult r2 = two.step(Eigen::Vector2d(a, 0.0));
        const rl::StepResult r1 = jets.step(Eigen::VectorXd::Constant(1, a));
        EXPECT_EQ(r2.reward, r1.reward);
        EXPECT_TRUE(r2.observation == r1.observation);
        EXPECT_EQ(r2.info.at("Cd"), r1.info.at("Cd"));
        EXPECT_EQ(r2.info.at("Cl"), r1.info.at("Cl"));
        EXPECT_EQ(r2.info.at("Qstar_jets"), r1.info.at("Qstar"));
        EXPECT_EQ(r2.info.at("amplitude_jets"), r1.info.at("amplitude"));
        EXPECT_EQ(r2.info.at("omega_rotation"), 0.0);
    }
}

TEST(TwoActuators, EachAnswersItsOwnComponent) {
    FlowControlEnvironment env(twoActuatorCase("ownComponent"));
    env.reset();
    // 50 steps of V ← V + 0.1 (a − V) from 0, each actuator in its units.
    const double reached = 1.0 - std::pow(0.9, 50);
    rl::StepResult r = env.step(Eigen::Vector2d(0.0, 0.5));
    EXPECT_EQ(r.info.at("amplitude_jets"), 0.0);
    EXPECT_EQ(r.info.at("Qstar_jets"), 0.0);
    EXPECT_NEAR(r.info.at("amplitude_rotation"), 10.0 * reached, 1e-12);
    EXPECT_EQ(r.info.at("omega_rotation"), r.info.at("amplitude_rotation"));
    EXPECT_EQ(r.info.count("amplitude"), 0u); // one actuator's keys only where there is one
    env.reset();
    r = env.step(Eigen::Vector2d(-1.0, 0.0));
    EXPECT_NEAR(r.info.at("amplitude_jets"), -1.5 * reached, 1e-12);
    EXPECT_NEAR(r.info.at("Qstar_jets"), -0.0582 * 1.5 * reached, 2e-4);
    EXPECT_EQ(r.info.at("omega_rotation"), 0.0);
}

TEST(TwoActuators, RotationLiftsTheCylinderAsTheMagnusEffectSays) {
    // Turning anticlockwise (ω > 0) the wall moves against the flow at the top and with it at the bottom:
    // the flow is faster below, the lift negative (Kutta–Joukowski: L' = −ρ U Γ, Γ = 2π R² ω).  Measured over
    // 8 actions (0.2 time units) from the stored flow, ω = −20, 0, 20: mean C_L 2.211, 0.136, −1.941 (C_L of
    // the last action 2.89, −1.08, −5.08), the response odd in ω to 0.1 %.
    FlowControlEnvironment env(twoActuatorCase("magnus"));
    const double backwards = episode(env, Eigen::Vector2d(0.0, -1.0), 8).meanCl;
    const double still = episode(env, Eigen::Vector2d(0.0, 0.0), 8).meanCl;
    const double forwards = episode(env, Eigen::Vector2d(0.0, 1.0), 8).meanCl;
    EXPECT_LT(forwards, still - 1.5);
    EXPECT_GT(backwards, still + 1.5);
    EXPECT_NEAR(backwards - still, still - forwards, 0.1 * (backwards - forwards));
}

TEST(TwoActuators, TrainingAndEvaluationRunATwoActionPolicy) {
    const fs::path dir = twoActuatorCase("training");
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 4");
    std::ofstream(dir / "constant/agentProperties") << shortTrainingAgent;
    const RunResult train = run((binDir / "dfTrain").string() + " -case " + dir.string());
    ASSERT_EQ(train.status, 0) << train.output;
    EXPECT_NE(
        train.output.find("actuator 1  : 'rotation', signal 'omega' on 1 rotatingWallVelocity (cylinder)"),
        std::string::npos)
        << train.output;
    EXPECT_NE(train.output.find("episode    4/4"), std::string::npos) << train.output;
    EXPECT_EQ(rl::readPolicy(dir / "training/policy", 1, 2).actionSize(), 2);

    const RunResult eval = run((binDir / "dfEval").string() + " -case " + dir.string() + " -actions 2");
    ASSERT_EQ(eval.status, 0) << eval.output;
    const fs::path forces = dir / "evaluation/postProcessing/forceCoeffs/4/coefficient.dat";
    EXPECT_NE(readFile(forces).find(
                  "# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v\tomega_cylinder\tQstar_jet1\tQstar_jet2\n"),
              std::string::npos);
    // Both actuators moved, and the written time holds where each got to.
    std::istringstream row(lastDataLine(forces));
    std::vector<double> values;
    for (double v; row >> v;)
        values.push_back(v);
    ASSERT_EQ(values.size(), 10u);
    EXPECT_NE(values[7], 0.0);
    EXPECT_NE(values[8], 0.0);
    const std::string U = readFile(dir / "evaluation/4.05/U");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(U, m, std::regex("cylinder\\s*\\{[^}]*omega\\s+([^;]+);")))
        << U.substr(0, 2000);
    EXPECT_NEAR(std::stod(m[1].str()), values[7], 1e-9 * std::abs(values[7]));
}
