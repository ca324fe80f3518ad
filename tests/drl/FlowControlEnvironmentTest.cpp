// The cylinder as an RL environment: reset restores the stored state bit for bit, an action
// period is what the settings say, the reward matches the forces, and environments run side by
// side in threads without sharing state.
#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include "../ErrorMessage.hpp"
#include "../control/PlantCase.hpp"
#include "drl/FlowControlEnvironment.hpp"
#include "postProcessing/ForceHistory.hpp"

using namespace dfdrl;
using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

/// The developed coarse case, with 3 actions per episode.
const fs::path& plantCase() {
    static const fs::path dir = [] {
        const fs::path d = copyOfDevelopedCase("environment");
        substituteInFile(d / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 3");
        return d;
    }();
    return dir;
}

struct Trajectory {
    std::vector<Eigen::VectorXd> observations;
    std::vector<double> rewards, cd, cl;
    std::vector<bool> truncated;
};

Trajectory episode(FlowControlEnvironment& env, const std::vector<double>& actions) {
    Trajectory t;
    t.observations.push_back(env.reset());
    for (double a : actions) {
        const rl::StepResult r = env.step(Eigen::VectorXd::Constant(1, a));
        t.observations.push_back(r.observation);
        t.rewards.push_back(r.reward);
        t.cd.push_back(r.info.at("Cd"));
        t.cl.push_back(r.info.at("Cl"));
        t.truncated.push_back(r.truncated);
    }
    return t;
}

void expectIdentical(const Trajectory& a, const Trajectory& b) {
    ASSERT_EQ(a.observations.size(), b.observations.size());
    for (std::size_t i = 0; i < a.observations.size(); ++i)
        EXPECT_TRUE(a.observations[i] == b.observations[i]) << "observation " << i;
    EXPECT_EQ(a.rewards, b.rewards);
    EXPECT_EQ(a.cd, b.cd);
    EXPECT_EQ(a.cl, b.cl);
}

const std::vector<double> someActions{1.0, -0.4, 0.7};

/// The line of baselineWindow in the case's controlProperties.
int windowLine(const fs::path& dir) {
    std::istringstream in(readFile(dir / "constant/controlProperties"));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find("baselineWindow:") != std::string::npos)
            return n;
    return 0;
}

} // namespace

TEST(FlowControlEnvironment, ReadsTheCaseAndMeasuresTheBaseline) {
    FlowControlEnvironment env(plantCase());
    EXPECT_EQ(env.initialTime(), 4.0);
    EXPECT_EQ(env.stepsPerAction(), 50);
    EXPECT_EQ(env.observationSize(), 1); // L_III^150
    EXPECT_EQ(env.actionSize(), 1);
    EXPECT_EQ(env.actionScale()[0], 1.5);
    const ForceHistory stored = ForceHistory::readFunctionObject(plantCase());
    EXPECT_EQ(env.baselineDrag(), baselineDrag(stored, 2.0, 4.0));
    EXPECT_GT(env.baselineDrag(), 3.0);
    EXPECT_LT(env.baselineDrag(), 3.4);
}

TEST(FlowControlEnvironment, ResetRestoresTheStoredStateBitForBit) {
    FlowControlEnvironment env(plantCase());
    const Trajectory first = episode(env, someActions);
    const Trajectory second = episode(env, someActions);
    expectIdentical(first, second);
    FlowControlEnvironment other(plantCase());
    expectIdentical(first, episode(other, someActions));
    // The actions did change the flow.
    EXPECT_NE(first.observations[0], first.observations[3]);
}

TEST(FlowControlEnvironment, ObservationIsTheSensorReadingOfTheStoredState) {
    FlowControlEnvironment env(plantCase());
    const Eigen::VectorXd s0 = env.reset();
    FlowCase stored(plantCase(), FlowCaseOptions{4.0, false});
    SensorArray sensors(stored.mesh(), SensorLayout::readFile(plantCase() / "constant/sensorProperties"));
    EXPECT_TRUE(s0 == sensors.sample(stored.flow().pressureAtVelocityTime(), stored.flow().U()));
}

TEST(FlowControlEnvironment, ZeroActionContinuesTheUncontrolledRun) {
    // The same 50 steps by cylinderFoamDRL: its coefficient.dat must hold the drag the
    // environment averages.
    const fs::path dir = copyOfDevelopedCase("continued");
    substituteInFile(dir / "system/controlDict", "endTime: 4", "endTime: 4.025");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const ForceHistory h =
        ForceHistory::readFile(dir / "postProcessing/forceCoeffs/4/coefficient.dat").window(4.0001, 5);
    ASSERT_EQ(h.size(), 50u);
    double cd = 0, cl = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        cd += h.column("Cd")[i] / 50.0;
        cl += h.column("Cl")[i] / 50.0;
    }
    FlowControlEnvironment env(plantCase());
    env.reset();
    const rl::StepResult step = env.step(Eigen::VectorXd::Zero(1));
    EXPECT_NEAR(step.info.at("Cd"), cd, 1e-9); // the file holds 10 significant digits
    EXPECT_NEAR(step.info.at("Cl"), cl, 1e-9);
    EXPECT_NEAR(step.info.at("time"), 4.025, 1e-12);
    EXPECT_EQ(step.info.at("Qstar"), 0.0);
    EXPECT_NEAR(step.reward, env.baselineDrag() - step.info.at("Cd") - 0.1 * std::abs(step.info.at("Cl")),
                1e-12);
}

TEST(FlowControlEnvironment, ActionsAreScaledSmoothedAndTheEpisodeEnds) {
    FlowControlEnvironment env(plantCase());
    env.reset();
    rl::StepResult r = env.step(Eigen::VectorXd::Constant(1, 1.0));
    // 50 steps of V ← V + 0.1 (1.5 − V) from 0
    EXPECT_NEAR(r.info.at("amplitude"), 1.5 * (1.0 - std::pow(0.9, 50)), 1e-12);
    EXPECT_NEAR(r.info.at("Qstar"), 0.0582 * r.info.at("amplitude"), 2e-4);
    EXPECT_FALSE(r.truncated);
    r = env.step(Eigen::VectorXd::Constant(1, 3.0)); // clipped to 1 by the agent-side box
    EXPECT_LE(r.info.at("amplitude"), 1.5);
    EXPECT_FALSE(r.truncated);
    r = env.step(Eigen::VectorXd::Constant(1, 0.0));
    EXPECT_TRUE(r.truncated);
    EXPECT_FALSE(r.terminated);
}

TEST(FlowControlEnvironment, EnvironmentsRunSideBySideInThreads) {
    FlowControlEnvironment a(plantCase()), b(plantCase());
    const std::vector<double> otherActions{-1.0, 0.2, 0.5};
    Trajectory ta, tb;
    std::thread first([&] { ta = episode(a, someActions); });
    std::thread second([&] { tb = episode(b, otherActions); });
    first.join();
    second.join();
    FlowControlEnvironment alone(plantCase());
    expectIdentical(ta, episode(alone, someActions));
    expectIdentical(tb, episode(alone, otherActions));
}

TEST(FlowControlEnvironment, BadEnvironmentSettingsNameFileLineAndKey) {
    const fs::path dir = copyOfDevelopedCase("badEnvironment");
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisod: 100");
    try {
        FlowControlEnvironment env(dir);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("controlProperties"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("actionsPerEpisode"), std::string::npos) << e.what();
    }
}

TEST(FlowControlEnvironment, BaselineWindowBeforeTheStoredRunsStartIsRefused) {
    // the stored run goes from 0 to 4: a window of 100 would reach back to -96 and, clipped, take in
    // the start-up transient
    const fs::path dir = copyOfDevelopedCase("longWindow");
    substituteInFile(dir / "constant/controlProperties", "baselineWindow: 2 ", "baselineWindow: 100 ");
    const std::string m = errorOf([&] { FlowControlEnvironment env(dir); });
    EXPECT_NE(m.find("controlProperties:" + std::to_string(windowLine(dir)) +
                     ":environment.baselineWindow: the "
                     "window [-96, 4] reaches before the start of the stored run at t = 0"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("baselineWindow can be at most 4"), std::string::npos) << m;
}

namespace {

/// A copy of the developed case with `environment.rewardWindow: window`.
fs::path caseWithRewardWindow(const std::string& name, const std::string& window) {
    const fs::path dir = copyOfDevelopedCase(name);
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 3");
    substituteInFile(dir / "constant/controlProperties", "liftWeight: 0.1",
                     "rewardWindow: " + window + "\n  liftWeight: 0.1");
    return dir;
}

double expectedReward(double baseline, double cd, double cl) {
    return baseline - cd - 0.1 * std::abs(cl);
}

} // namespace

TEST(FlowControlEnvironment, RewardWindowOfTwoActionsReachesBackIntoTheStoredRun) {
    FlowControlEnvironment paper(plantCase());
    FlowControlEnvironment twoActions(caseWithRewardWindow("rewardWindow", "0.05"));
    EXPECT_EQ(paper.rewardSamples(), 50);
    EXPECT_EQ(twoActions.rewardSamples(), 100);
    const Trajectory a = episode(paper, someActions);
    const Trajectory b = episode(twoActions, someActions);
    // The flow does not know the reward; the reward of an action averages it with the one before,
    // and the first action's with the stored run's last 50 steps before t = 4.
    EXPECT_EQ(a.cd, b.cd);
    EXPECT_EQ(a.cl, b.cl);
    const ForceHistory before =
        ForceHistory::readFunctionObject(plantCase()).window(3.975 + 1e-9, 4.0 + 1e-9);
    ASSERT_EQ(before.size(), 50u);
    double cd0 = 0, cl0 = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
        cd0 += before.column("Cd")[i] / 50.0;
        cl0 += before.column("Cl")[i] / 50.0;
    }
    const double base = twoActions.baselineDrag();
    EXPECT_NEAR(b.rewards[0], expectedReward(base, 0.5 * (cd0 + b.cd[0]), 0.5 * (cl0 + b.cl[0])), 1e-12);
    for (std::size_t k = 1; k < 3; ++k)
        EXPECT_NEAR(b.rewards[k],
                    expectedReward(base, 0.5 * (b.cd[k - 1] + b.cd[k]), 0.5 * (b.cl[k - 1] + b.cl[k])), 1e-12)
            << "action " << k;
    EXPECT_NE(a.rewards, b.rewards);
    // A reset starts the window again from the stored run.
    expectIdentical(b, episode(twoActions, someActions));
}

TEST(FlowControlEnvironment, RewardWindowOfAnActionIsThePapersReward) {
    FlowControlEnvironment paper(plantCase());
    FlowControlEnvironment same(caseWithRewardWindow("rewardWindowOne", "0.025"));
    expectIdentical(episode(paper, someActions), episode(same, someActions));
}

TEST(FlowControlEnvironment, BadRewardWindowsNameFileLineAndKey) {
    const fs::path odd = caseWithRewardWindow("oddRewardWindow", "0.0251");
    std::string m = errorOf([&] { FlowControlEnvironment env(odd); });
    EXPECT_NE(
        m.find("controlProperties:22:environment.rewardWindow: rewardWindow 0.0251 is not a whole number of "
               "time steps of 0.0005"),
        std::string::npos)
        << m;
    // the stored run holds 8 000 steps' forces before t = 4
    const fs::path longer = caseWithRewardWindow("longRewardWindow", "5");
    m = errorOf([&] { FlowControlEnvironment env(longer); });
    EXPECT_NE(
        m.find(
            "controlProperties:22:environment.rewardWindow: rewardWindow 5 averages the last 10000 samples"),
        std::string::npos)
        << m;
    EXPECT_NE(m.find("coefficient.dat"), std::string::npos) << m;
}
