// The PPO agent: GAE against hand-computed values, the losses' gradients against central differences, the
// clip, reproducibility, resuming, its settings, and one seeded learning run (no retries).
#include "rl/PpoAgent.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <gtest/gtest.h>

#include "LearningRun.hpp"

#include "../ErrorMessage.hpp"
#include "GradientCheck.hpp"
#include "io/Dictionary.hpp"
#include "rl/AgentProperties.hpp"
#include "rl/Checkpoint.hpp"
#include "rl/LinearQuadratic.hpp"
#include "rl/Pendulum.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;
using test::centralDifferences;
using test::gradientsAgree;

// --- GAE -------------------------------------------------------------------------------------------------

// gamma 0.9, lambda 0.5 (gamma lambda = 0.45), rewards 1 2 3, values 0.5 1.0 1.5.
TEST(GeneralisedAdvantages, ATerminatedEpisodeDoesNotBootstrap) {
    // The episode terminates at the third step: its next value (99) must not count.
    const std::vector<GaeStep> steps{
        {1, 0.5, 1.0, false, false}, {2, 1.0, 1.5, false, false}, {3, 1.5, 99, true, true}};
    const std::vector<double> a = generalisedAdvantages(steps, 0.9, 0.5);
    // delta = 1 + 0.9 - 0.5 = 1.4, 2 + 1.35 - 1 = 2.35, 3 - 1.5 = 1.5
    EXPECT_DOUBLE_EQ(a[2], 1.5);
    EXPECT_DOUBLE_EQ(a[1], 2.35 + 0.45 * 1.5);
    EXPECT_DOUBLE_EQ(a[0], 1.4 + 0.45 * (2.35 + 0.45 * 1.5));
}

TEST(GeneralisedAdvantages, ATruncatedEpisodeBootstrapsAndTheNextEpisodeDoesNotReachBack) {
    // A time limit after the second step (the value of its last state: 2), then a new episode's first step,
    // cut by the end of the rollout (the value of the state it reached: 4).
    const std::vector<GaeStep> steps{
        {1, 0.5, 1.0, false, false}, {2, 1.0, 2.0, false, true}, {3, 1.5, 4.0, false, false}};
    const std::vector<double> a = generalisedAdvantages(steps, 0.9, 0.5);
    EXPECT_DOUBLE_EQ(a[2], 3 + 0.9 * 4.0 - 1.5);
    EXPECT_DOUBLE_EQ(a[1], 2 + 0.9 * 2.0 - 1.0);
    EXPECT_DOUBLE_EQ(a[0], 1 + 0.9 * 1.0 - 0.5 + 0.45 * (2 + 0.9 * 2.0 - 1.0));
}

// --- losses ----------------------------------------------------------------------------------------------

struct LossProblem {
    GaussianActor<double> actor;
    Mlp<double> value;
    Eigen::MatrixXd states, preSquash;
    Eigen::RowVectorXd logProb, advantages;
};

// A small actor and value network, 8 samples with advantages of both signs, and old log-probabilities that
// are the current ones shifted by `logRatio` (so that rho = exp(logRatio) before any step).
LossProblem lossProblem(const Eigen::RowVectorXd& logRatio) {
    Rng rng(7);
    LossProblem p{GaussianActor<double>(3, 2, {5, 4}, rng),
                  Mlp<double>(3, {5}, 1, rng),
                  Eigen::MatrixXd(3, 8),
                  Eigen::MatrixXd(2, 8),
                  Eigen::RowVectorXd(8),
                  Eigen::RowVectorXd(8)};
    rng.fillNormal(p.states);
    rng.fillNormal(p.preSquash);
    rng.fillNormal(p.advantages);
    GaussianActor<double>::Workspace ws;
    p.actor.likelihood(p.states, p.preSquash, ws);
    p.logProb = ws.logProb() - logRatio;
    return p;
}

TEST(PpoLosses, PolicyLossGradientMatchesCentralDifferencesInsideAndOutsideTheClip) {
    Eigen::RowVectorXd logRatio(8);
    logRatio << 0.0, 0.05, -0.05, 0.5, -0.5, 0.1, -0.4, 0.3; // some ratios inside [0.8, 1.2], some outside
    LossProblem p = lossProblem(logRatio);
    GaussianActor<double>::Workspace ws;
    Eigen::VectorXd gradient;
    ppoPolicyLoss<double>(p.actor, p.states, p.preSquash, p.logProb, p.advantages, 0.2, 0.01, ws, &gradient);
    const Eigen::VectorXd numeric = centralDifferences(
        [&] {
            return ppoPolicyLoss<double>(p.actor, p.states, p.preSquash, p.logProb, p.advantages, 0.2, 0.01,
                                         ws, nullptr)
                .loss;
        },
        p.actor.network().parameters());
    EXPECT_TRUE(gradientsAgree(gradient, numeric, 1e-6));
}

TEST(PpoLosses, PolicyGradientIsZeroWhereTheRatioLeftTheClipRangeInTheAdvantagesDirection) {
    LossProblem p = lossProblem(Eigen::RowVectorXd::Zero(8));
    // rho = 1.5 where A > 0 and rho = 0.6 where A < 0: every sample is clipped.
    GaussianActor<double>::Workspace ws;
    p.actor.likelihood(p.states, p.preSquash, ws);
    for (Eigen::Index j = 0; j < 8; ++j)
        p.logProb[j] = ws.logProb()[j] - std::log(p.advantages[j] > 0 ? 1.5 : 0.6);
    Eigen::VectorXd gradient;
    const PpoPolicyLoss loss = ppoPolicyLoss<double>(p.actor, p.states, p.preSquash, p.logProb, p.advantages,
                                                     0.2, 0.0, ws, &gradient);
    EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(loss.clipFraction, 1.0);
    // and the numerical gradient agrees that the loss is flat there
    const Eigen::VectorXd numeric = centralDifferences(
        [&] {
            return ppoPolicyLoss<double>(p.actor, p.states, p.preSquash, p.logProb, p.advantages, 0.2, 0.0,
                                         ws, nullptr)
                .loss;
        },
        p.actor.network().parameters());
    EXPECT_LT(numeric.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PpoLosses, ValueLossGradientMatchesCentralDifferencesClippedOrNot) {
    LossProblem p = lossProblem(Eigen::RowVectorXd::Zero(8));
    Mlp<double>::Workspace ws;
    const Eigen::RowVectorXd v = p.value.forward(p.states, ws);
    Eigen::RowVectorXd oldValues(8), returns(8);
    // old values close to and far from the current ones (|V - V_old| below and above the clip 0.3)
    oldValues << v[0] + 0.1, v[1] - 0.5, v[2] + 0.6, v[3] - 0.05, v[4], v[5] + 1.0, v[6] - 0.2, v[7] + 0.4;
    returns = p.advantages + v;
    for (const std::optional<double> clip : {std::optional<double>(), std::optional<double>(0.3)}) {
        Eigen::VectorXd gradient;
        ppoValueLoss<double>(p.value, p.states, returns, oldValues, clip, ws, &gradient);
        const Eigen::VectorXd numeric = centralDifferences(
            [&] { return ppoValueLoss<double>(p.value, p.states, returns, oldValues, clip, ws, nullptr); },
            p.value.parameters());
        EXPECT_TRUE(gradientsAgree(gradient, numeric, 1e-6)) << (clip ? "clipped" : "unclipped");
    }
}

// --- the agent -------------------------------------------------------------------------------------------

// Small networks and short rollouts, for the tests that are not about learning.
PpoSettings small() {
    PpoSettings s;
    s.actorHidden = {16, 16};
    s.valueHidden = {16, 16};
    s.rolloutSteps = 256;
    s.epochs = 3;
    s.minibatches = 4;
    s.entropyCoefficient = 0.01;
    s.valueClip = 0.5;
    return s;
}

StateLifter pendulumLifter() {
    StateLifterSettings s;
    s.history = 2; // dynamic features with running standardisation: the state transform matters
    return StateLifter(3, 1, s);
}

std::string agentBytes(const Agent& agent, const fs::path& file) {
    fs::create_directories(file.parent_path());
    BinaryWriter out(FileKind::checkpoint);
    agent.write(out);
    out.commit(file);
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path testDir = fs::path(DFDRL_BINARY_DIR) / "tests" / "rl" / "ppo";

std::vector<double> returnsOf(Agent& agent, std::vector<Environment*> envs, StateLifter& lifter,
                              const TrainSettings& settings) {
    std::vector<double> returns;
    train(agent, envs, lifter, settings,
          [&](const EpisodeSummary& e) { returns.push_back(e.episodeReturn); });
    return returns;
}

TEST(PpoAgent, UpdatesOnceEveryStreamsRolloutIsFull) {
    PpoSettings s = small();
    s.rolloutSteps = 300; // not a multiple of Pendulum's 200-step episodes: rollouts span episodes
    PpoAgent agent(8, 1, s, 1);
    StateLifter lifter = pendulumLifter();
    Pendulum a, b;
    std::vector<long> updatedAt;
    train(agent, {&a, &b}, lifter, {.maxEnvSteps = 1600, .seed = 2}, [&](const EpisodeSummary& e) {
        if (e.updates > 0)
            updatedAt.push_back(e.episode);
    });
    // 800 steps per stream: updates after the 300th and the 600th, in the second and third rounds, at the
    // step of the last stream (environment 1: episodes 3 and 5); epochs x minibatches gradient steps each
    EXPECT_EQ(agent.counters().envSteps, 1600);
    EXPECT_EQ(agent.counters().updates, 2 * s.epochs * s.minibatches);
    EXPECT_EQ(agent.rolloutSize(0), 200);
    EXPECT_EQ(agent.rolloutSize(1), 200);
    EXPECT_EQ(updatedAt, (std::vector<long>{3, 5}));
}

TEST(PpoAgent, SameSeedGivesBitIdenticalTraining) {
    std::vector<std::vector<double>> returns;
    std::vector<std::string> bytes;
    for (int run = 0; run < 2; ++run) {
        PpoAgent agent(8, 1, small(), 4);
        StateLifter lifter = pendulumLifter();
        Pendulum a, b;
        returns.push_back(returnsOf(agent, {&a, &b}, lifter, {.maxEnvSteps = 2000, .seed = 9}));
        bytes.push_back(agentBytes(agent, testDir / fmt::format("same{}.agent", run)));
    }
    EXPECT_EQ(returns[0], returns[1]);
    EXPECT_EQ(bytes[0], bytes[1]);
    PpoAgent other(8, 1, small(), 5);
    EXPECT_NE(agentBytes(other, testDir / "other.agent"), bytes[0]);
}

TEST(PpoAgent, ResumedTrainingIsBitIdenticalToAnUninterruptedOne) {
    Pendulum env;
    PpoAgent straight(8, 1, small(), 5);
    StateLifter straightLifter = pendulumLifter();
    const std::vector<double> all =
        returnsOf(straight, {&env}, straightLifter, {.maxEnvSteps = 1400, .seed = 77});

    // 600 steps: two updates and 88 steps into the third rollout, which the checkpoint must carry.
    PpoAgent first(8, 1, small(), 5);
    StateLifter firstLifter = pendulumLifter();
    std::vector<double> joined = returnsOf(first, {&env}, firstLifter, {.maxEnvSteps = 600, .seed = 77});
    ASSERT_EQ(first.rolloutSize(0), 600 - 2 * 256);
    writeCheckpoint(testDir / "half.ckpt", first, firstLifter);

    PpoAgent resumed(8, 1, small(), 999); // another seed: everything must come from the file
    StateLifter resumedLifter = pendulumLifter();
    readCheckpoint(testDir / "half.ckpt", resumed, resumedLifter);
    const std::vector<double> rest =
        returnsOf(resumed, {&env}, resumedLifter, {.maxEnvSteps = 1400, .seed = 77});
    joined.insert(joined.end(), rest.begin(), rest.end());
    EXPECT_EQ(joined, all);
    EXPECT_EQ(agentBytes(resumed, testDir / "resumed.agent"),
              agentBytes(straight, testDir / "straight.agent"));
}

TEST(PpoAgent, ACheckpointOfAnotherAlgorithmIsRefusedNamingTheFileAndBoth) {
    SacSettings sac;
    sac.actorHidden = sac.criticHidden = {16, 16};
    sac.bufferSize = 100;
    sac.batchSize = 10;
    const SacAgent sacAgent(8, 1, sac, 1);
    StateLifter lifter = pendulumLifter();
    const fs::path file = testDir / "sac.ckpt";
    fs::create_directories(testDir);
    writeCheckpoint(file, sacAgent, lifter);
    PpoAgent ppo(8, 1, small(), 1);
    const std::string m = dfdrl::test::errorOf([&] { readCheckpoint(file, ppo, lifter); });
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find("written by a SAC agent"), std::string::npos) << m;
    EXPECT_NE(m.find("algorithm is PPO"), std::string::npos) << m;
}

TEST(PpoAgent, ItsPolicyIsAGaussianActorThatPolicyFilesHold) {
    PpoAgent agent(8, 1, small(), 3);
    StateLifter lifter = pendulumLifter();
    writePolicy(testDir / "policy", agent.actor(), lifter);
    const Policy policy = readPolicy(testDir / "policy");
    const Eigen::VectorXd state = Eigen::VectorXd::LinSpaced(8, -1, 1);
    EXPECT_EQ(policy.actor.deterministic(state.cast<Real>()),
              agent.actor().deterministic(state.cast<Real>()));
    EXPECT_EQ(agent.act(state), agent.actor().deterministic(state.cast<Real>()).cast<double>());
}

// --- settings --------------------------------------------------------------------------------------------

std::string errorReading(const std::string& text) {
    return dfdrl::test::errorOf(
        [&] { AgentProperties::read(Dictionary::fromString(text, "constant/agentProperties")); });
}

TEST(PpoSettings, AlgorithmPpoReadsItsBlockAndThePresetWithOverrides) {
    const AgentProperties p = AgentProperties::read(Dictionary::fromString(
        "algorithm: PPO\nppo:\n  preset: rabault2019\n  gamma: 0.95\n", "constant/agentProperties"));
    EXPECT_EQ(p.algorithm, "PPO");
    EXPECT_EQ(p.ppo.actorHidden, (std::vector<int>{512, 512}));
    EXPECT_EQ(p.ppo.entropyCoefficient, 0.01);
    EXPECT_EQ(p.ppo.gamma, 0.95);
    const std::unique_ptr<Agent> agent = makeAgent(p, 4, 2);
    EXPECT_EQ(agent->algorithm(), "PPO");
    EXPECT_EQ(agent->actor().network().layerSizes(), (std::vector<int>{4, 512, 512, 4}));
    const AgentProperties defaults = AgentProperties::read(Dictionary::fromString("algorithm: PPO\n", "a"));
    EXPECT_EQ(defaults.ppo.rolloutSteps, PpoSettings{}.rolloutSteps);
}

TEST(PpoSettings, AnUnknownKeyIsRefusedWithASuggestion) {
    const std::string m = errorReading("algorithm: PPO\nppo:\n  clipRatoi: 0.1\n");
    EXPECT_NE(m.find("constant/agentProperties:3:ppo.clipRatoi"), std::string::npos) << m;
    EXPECT_NE(m.find("clipRatio"), std::string::npos) << m;
}

TEST(PpoSettings, OutOfRangeValuesAreRefusedNamingFileLineAndKey) {
    for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
             {"  clipRatio: 1.5\n", ":3:ppo.clipRatio"},
             {"  lambda: -0.1\n", ":3:ppo.lambda"},
             {"  epochs: 0\n", ":3:ppo.epochs"},
             {"  rolloutSteps: 8\n  minibatches: 16\n", ":4:ppo.minibatches"},
             {"  valueClip: 0\n", ":3:ppo.valueClip"},
             {"  preset: rabault2018\n", ":3:ppo.preset"},
             {"  actorHidden: [64, 0]\n", ":2:ppo"}}) {
        const std::string m = errorReading("algorithm: PPO\nppo:\n" + text);
        EXPECT_NE(m.find("constant/agentProperties" + where), std::string::npos) << text << " -> " << m;
    }
}

TEST(PpoSettings, AnotherAlgorithmsBlockIsRefused) {
    const std::string m = errorReading("ppo:\n  epochs: 4\n");
    EXPECT_NE(m.find("constant/agentProperties:1:ppo"), std::string::npos) << m;
    EXPECT_NE(m.find("the algorithm is SAC"), std::string::npos) << m;
}

// --- learning --------------------------------------------------------------------------------------------

using test::LearningRun;

LearningRun learn(Environment& env, StateLifter lifter, const PpoSettings& settings, long steps,
                  std::uint64_t seed) {
    PpoAgent agent(lifter.stateSize(), 1, settings, seed);
    return test::trainAndScore(agent, env, lifter, steps, seed);
}

// Pendulum-v1 on the default settings (PpoSettings{}: the PPO paper's MuJoCo settings) and the vanilla state
// with its default (running) standardisation, 400 000 steps (2 000 episodes, about 5 s on one loaded core).
// Measured for training seeds 1-3 (100 evaluation episodes): -150, -145, -145 at 400 000 steps; -166, -403,
// -146 at 200 000; -234, -614, -265 at 100 000, hence 400 000.  SAC's test reaches -250 in 10 000 steps: PPO
// is on-policy and needs far more samples, but each costs little.  A random policy scores about -1 200.
TEST(PpoLearning, PendulumSwingUpWithTheDefaultSettings) {
    Pendulum env;
    const LearningRun run =
        learn(env, StateLifter(3, 1, StateLifterSettings::vanilla()), PpoSettings{}, 400000, 1);
    RecordProperty("meanReturn", std::to_string(run.meanReturn));
    std::printf("PPO, Pendulum, default settings, 400000 steps: mean evaluation return %.1f in %.1f s\n",
                run.meanReturn, run.seconds);
    EXPECT_GE(run.meanReturn, -250.0);
}

} // namespace
} // namespace dfdrl::rl
