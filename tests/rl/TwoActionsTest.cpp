// An action of two components through everything of rl (the flow with two actuators, issue 16): the
// environment's clip and per-component scale, the dynamic feature's two action columns, SAC and PPO
// resuming bit for bit from their checkpoints, policy files and exports, the agentProperties path, and
// one seeded learning run (no retries) that must act on each component through its own output.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "LearningRun.hpp"

#include "../ErrorMessage.hpp"
#include "io/Dictionary.hpp"
#include "rl/AgentProperties.hpp"
#include "rl/Checkpoint.hpp"
#include "rl/PolicyExport.hpp"
#include "rl/PpoAgent.hpp"
#include "rl/Random.hpp"
#include "rl/SacAgent.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;

// Targets crossed over: the observation x is drawn in [−1, 1]² at every step, and the reward is
// −((u_1 − x_2)² + (u_2 + x_1)²), so the best action is u = (x_2, −x_1), whatever came before: each output
// must follow the other input.  The first component's actions reach 2, the second's 1.5, so that an agent's
// action means something else in each.  Episodes of 10 steps.  A uniformly random policy returns about −27,
// the zero action −6.7 per episode.
class CrossedTargets final : public Environment {
public:
    int observationSize() const override { return 2; }
    int actionSize() const override { return 2; }
    Eigen::VectorXd actionScale() const override { return Eigen::Vector2d(2.0, 1.5); }

private:
    Eigen::VectorXd resetEpisode(std::optional<std::uint64_t> seed) override {
        if (seed)
            rng_ = Rng(*seed);
        steps_ = 0;
        return draw();
    }
    StepResult stepPhysical(const Eigen::VectorXd& u) override {
        StepResult r;
        r.reward = -((u[0] - x_[1]) * (u[0] - x_[1]) + (u[1] + x_[0]) * (u[1] + x_[0]));
        r.info = {{"u1", u[0]}, {"u2", u[1]}};
        r.observation = draw();
        r.truncated = ++steps_ >= 10;
        return r;
    }
    Eigen::VectorXd draw() {
        x_ = Eigen::Vector2d(rng_.uniform(-1.0, 1.0), rng_.uniform(-1.0, 1.0));
        return x_;
    }

    Rng rng_{0};
    Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
    int steps_ = 0;
};

// The dynamic feature of the flow cases: 2 rows of (x_1, x_2, a_1, a_2), running standardisation.
StateLifter twoRowLifter() {
    StateLifterSettings s;
    s.history = 2;
    return StateLifter(2, 2, s);
}

SacSettings smallSac() {
    SacSettings s;
    s.actorHidden = s.criticHidden = {16, 16};
    s.batchSize = 32;
    s.bufferSize = 400; // wraps within the resume test's 600 steps
    s.warmupSteps = 100;
    s.nStep = 2;
    return s;
}

PpoSettings smallPpo() {
    PpoSettings s;
    s.actorHidden = s.valueHidden = {16, 16};
    s.rolloutSteps = 128;
    s.minibatches = 4;
    s.epochs = 2;
    return s;
}

fs::path testDir() {
    const fs::path d = fs::path(DFDRL_BINARY_DIR) / "tests/rl/twoActions";
    fs::create_directories(d);
    return d;
}

std::string bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Trains `steps`, or half of them, a checkpoint and the other half in an agent made with another seed: the
/// two checkpoints at the end must be the same bytes.
template <class MakeAgent> void expectResumeBitForBit(MakeAgent make, long steps, const std::string& name) {
    CrossedTargets env;
    std::unique_ptr<Agent> straight = make(1);
    StateLifter straightLifter = twoRowLifter();
    train(*straight, env, straightLifter, {.maxEnvSteps = steps, .seed = 3});

    std::unique_ptr<Agent> first = make(1);
    StateLifter firstLifter = twoRowLifter();
    train(*first, env, firstLifter, {.maxEnvSteps = steps / 2, .seed = 3});
    writeCheckpoint(testDir() / (name + "-half.ckpt"), *first, firstLifter);
    std::unique_ptr<Agent> resumed = make(999);
    StateLifter resumedLifter = twoRowLifter();
    readCheckpoint(testDir() / (name + "-half.ckpt"), *resumed, resumedLifter);
    train(*resumed, env, resumedLifter, {.maxEnvSteps = steps, .seed = 3});

    EXPECT_EQ(resumed->counters().updates, straight->counters().updates);
    EXPECT_GT(straight->counters().updates, 0);
    writeCheckpoint(testDir() / (name + "-straight.ckpt"), *straight, straightLifter);
    writeCheckpoint(testDir() / (name + "-resumed.ckpt"), *resumed, resumedLifter);
    EXPECT_TRUE(bytes(testDir() / (name + "-straight.ckpt")) == bytes(testDir() / (name + "-resumed.ckpt")));
}

} // namespace

TEST(TwoActions, TheEnvironmentClipsAndScalesEachComponent) {
    CrossedTargets env;
    env.reset(1);
    const StepResult r = env.step(Eigen::Vector2d(3.0, -0.5));
    EXPECT_EQ(r.info.at("u1"), 2.0); // clipped to 1, times 2
    EXPECT_EQ(r.info.at("u2"), -0.75);
    EXPECT_THROW(env.step(Eigen::VectorXd::Zero(1)), InputError);
}

TEST(TwoActions, TheDynamicFeatureHoldsBothActionsInEveryRow) {
    StateLifterSettings raw;
    raw.history = 2;
    raw.standardisation = Standardisation::none;
    raw.actionScale = 0.5;
    StateLifter lifter(1, 2, raw);
    EXPECT_EQ(lifter.stateSize(), 6);
    EXPECT_EQ(lifter.reset(Eigen::VectorXd::Constant(1, 3.0)),
              (Eigen::VectorXd(6) << 3, 0, 0, 3, 0, 0).finished());
    // Rows oldest first: (reading, a_1, a_2), the action that led to the reading.
    EXPECT_EQ(lifter.push(Eigen::VectorXd::Constant(1, 5.0), Eigen::Vector2d(0.4, -1.0)),
              (Eigen::VectorXd(6) << 3, 0, 0, 5, 0.2, -0.5).finished());
    EXPECT_THROW(lifter.push(Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 0.4)),
                 InputError);
}

TEST(TwoActions, SacResumesFromItsCheckpointBitForBit) {
    expectResumeBitForBit(
        [](std::uint64_t seed) {
            return std::make_unique<SacAgent>(twoRowLifter().stateSize(), 2, smallSac(), seed);
        },
        600, "sac");
}

TEST(TwoActions, PpoResumesFromItsCheckpointBitForBit) {
    expectResumeBitForBit(
        [](std::uint64_t seed) {
            return std::make_unique<PpoAgent>(twoRowLifter().stateSize(), 2, smallPpo(), seed);
        },
        600, "ppo");
}

TEST(TwoActions, PolicyFilesAndExportsActAsTheTrainedActor) {
    CrossedTargets env;
    SacAgent agent(twoRowLifter().stateSize(), 2, smallSac(), 4);
    StateLifter lifter = twoRowLifter();
    train(agent, env, lifter, {.maxEnvSteps = 300, .seed = 5});
    StateLifter frozen = lifter;
    frozen.setFrozen(true);
    writePolicy(testDir() / "policy", agent.actor(), frozen);
    const Policy policy = readPolicy(testDir() / "policy", 2, 2);
    EXPECT_EQ(policy.actionSize(), 2);
    exportPolicy(policy, testDir() / "policy.json");
    const Policy imported = readPolicy(testDir() / "policy.json", 2, 2);
    const std::vector<double> trained = evaluate(agent.actor(), env, frozen, 3, 11);
    EXPECT_EQ(evaluate(policy.actor, env, policy.lifter, 3, 11), trained);
    EXPECT_EQ(evaluate(imported.actor, env, imported.lifter, 3, 11), trained);
    // A controller of one actuator cannot run it.
    const std::string e = dfdrl::test::errorOf([&] { readPolicy(testDir() / "policy", 2, 1); });
    EXPECT_TRUE(dfdrl::test::contains(
        e, "the policy was trained for 2 observations and 2 actions, but the environment has "
           "2 observations and 1 actions"));
}

TEST(TwoActions, AgentPropertiesMakeEitherAgentForTwoActions) {
    for (const std::string algorithm : {"SAC", "PPO"}) {
        const Dictionary d = Dictionary::fromString("algorithm: " + algorithm + "\nstate:\n  history: 3\n",
                                                    "constant/agentProperties");
        const AgentProperties p = AgentProperties::read(d);
        StateLifter lifter(4, 2, p.lifter);
        EXPECT_EQ(lifter.stateSize(), 3 * (4 + 2));
        const std::unique_ptr<Agent> agent = makeAgent(p, lifter.stateSize(), 2);
        EXPECT_EQ(agent->actionSize(), 2) << algorithm;
        EXPECT_EQ(agent->actor().actionSize(), 2) << algorithm;
        EXPECT_EQ(agent->explore(lifter.reset(Eigen::Vector4d(1, 2, 3, 4)), 0).size(), 2) << algorithm;
    }
}

// SAC with the settings of SacLearning's tests (rl-baselines3-zoo's on Pendulum: lr 1e-3, automatic alpha,
// batch 256, 64 x 64), through the dynamic feature with both action columns, 4000 steps (2 s).  Measured for
// seeds 1-3: mean evaluation return -0.011, -0.026, -0.019; the deterministic physical action at x = (0.5, 0)
// (-0.011, -0.488), (0.004, -0.457), (0.011, -0.493) and at (0, 0.5) (0.504, 0.008), (0.456, 0.005),
// (0.474, 0.033), where (0, -0.5) and (0.5, 0) are best.
TEST(TwoActions, SacLearnsToFollowEachTargetWithItsOwnComponent) {
    SacSettings s;
    s.actorHidden = s.criticHidden = {64, 64};
    s.actorLearningRate = s.criticLearningRate = s.alphaLearningRate = 1e-3;
    s.gamma = 0.97;
    s.autoAlpha = true;
    s.alpha = 1.0;
    s.batchSize = 256;
    s.bufferSize = 1000000;
    s.warmupSteps = 100;
    CrossedTargets env;
    StateLifter lifter = twoRowLifter();
    SacAgent agent(lifter.stateSize(), 2, s, 1);
    const test::LearningRun run = test::trainAndScore(agent, env, lifter, 4000, 1);
    // The physical action actionScale .* tanh(mu) of the policy at the start of an episode at x.
    StateLifter probe = lifter;
    probe.setFrozen(true);
    const auto physical = [&](const Eigen::Vector2d& x) {
        const Eigen::VectorXd a =
            agent.actor().deterministic(probe.reset(x).cast<Real>()).col(0).cast<double>();
        return Eigen::Vector2d(a.cwiseProduct(env.actionScale()));
    };
    const Eigen::Vector2d right = physical({0.5, 0.0}), up = physical({0.0, 0.5});
    std::printf(
        "crossed targets: mean evaluation return %.4f in %.1f s; u(0.5, 0) = (%.3f, %.3f), u(0, 0.5) = "
        "(%.3f, %.3f)\n",
        run.meanReturn, run.seconds, right[0], right[1], up[0], up[1]);
    EXPECT_GT(run.meanReturn, -0.1);
    EXPECT_LT((right - Eigen::Vector2d(0.0, -0.5)).norm(), 0.1);
    EXPECT_LT((up - Eigen::Vector2d(0.5, 0.0)).norm(), 0.1);
}

} // namespace dfdrl::rl
