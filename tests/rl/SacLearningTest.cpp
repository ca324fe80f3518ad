// Seeded, deterministic learning tests of the SAC agent on Pendulum-v1 (one run each, no retries).
#include <chrono>
#include <cstdio>
#include <numeric>

#include <gtest/gtest.h>

#include "LearningRun.hpp"

#include "rl/LinearQuadratic.hpp"
#include "rl/Pendulum.hpp"
#include "rl/SacAgent.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

using test::LearningRun;

// The settings of rl-baselines3-zoo's SAC on Pendulum-v1 (SB3 defaults with lr 1e-3): gamma 0.99, tau 0.005,
// automatic alpha from 1 with target entropy -1, 100 random steps, one update per step; the observation is
// fed as it is (vanilla lifter, no standardisation).
SacSettings zooSettings(int hidden, int batch) {
    SacSettings s;
    s.actorHidden = {hidden, hidden};
    s.criticHidden = {hidden, hidden};
    s.actorLearningRate = s.criticLearningRate = s.alphaLearningRate = 1e-3;
    s.gamma = 0.99;
    s.autoAlpha = true;
    s.alpha = 1.0;
    s.batchSize = batch;
    s.bufferSize = 1000000;
    s.warmupSteps = 100;
    return s;
}

// Pendulum seen through its angle alone, (cos theta, sin theta): the velocity, half of the state, is hidden.
// The toy version of the paper's sparse sensing.
class AngleOnlyPendulum final : public Environment {
public:
    int observationSize() const override { return 2; }
    int actionSize() const override { return 1; }
    Eigen::VectorXd actionScale() const override { return Eigen::VectorXd::Ones(1); } // the inner one scales
private:
    Eigen::VectorXd resetEpisode(std::optional<std::uint64_t> seed) override {
        return pendulum_.reset(seed).head(2);
    }
    StepResult stepPhysical(const Eigen::VectorXd& action) override {
        StepResult r = pendulum_.step(action);
        r.observation.conservativeResize(2);
        return r;
    }
    Pendulum pendulum_;
};

LearningRun learn(Environment& env, StateLifter lifter, const SacSettings& settings, long steps,
                  std::uint64_t seed) {
    SacAgent agent(lifter.stateSize(), 1, settings, seed);
    return test::trainAndScore(agent, env, lifter, steps, seed);
}

LearningRun learnPendulum(const SacSettings& settings, long steps, std::uint64_t seed) {
    StateLifterSettings raw = StateLifterSettings::vanilla();
    raw.standardisation = Standardisation::none;
    Pendulum env;
    return learn(env, StateLifter(3, 1, raw), settings, steps, seed);
}

// 64 x 64 networks, batch 128, 10 000 steps (50 episodes), about 3 s of CPU.  Measured for training seeds
// 1-4: mean evaluation return -145 to -150 at 10 000 steps, but -148 to -395 at 6 000, hence 10 000.  A
// random policy scores about -1 200, one that swings up but cannot hold the pendulum about -400 to -700.
TEST(SacLearning, PendulumSwingUpWithSmallNetworks) {
    const LearningRun run = learnPendulum(zooSettings(64, 128), 10000, 1);
    RecordProperty("meanReturn", std::to_string(run.meanReturn));
    std::printf("Pendulum, 64x64, 10000 steps: mean evaluation return %.1f in %.1f s\n", run.meanReturn,
                run.seconds);
    EXPECT_GE(run.meanReturn, -250.0);
}

// Algorithm 1 in miniature: with the angle alone the agent cannot tell where the pendulum is going, and
// vanilla feedback fails; the last 4 readings and actions (dynamic features) restore the velocity.  Measured
// at 15 000 steps, training seeds 1-5: lifted -150 to -212; vanilla (seeds 1-3) -1 146 to -1 271.
TEST(DynamicFeatureLifting, RecoversTheHiddenVelocityOfAnAngleOnlyPendulum) {
    StateLifterSettings lifted;
    lifted.history = 4;
    lifted.standardisation = Standardisation::none; // cos and sin are already of order one
    StateLifterSettings vanilla = StateLifterSettings::vanilla();
    vanilla.standardisation = Standardisation::none;
    AngleOnlyPendulum env;
    const LearningRun withFeatures = learn(env, StateLifter(2, 1, lifted), zooSettings(64, 128), 15000, 1);
    const LearningRun withoutFeatures =
        learn(env, StateLifter(2, 1, vanilla), zooSettings(64, 128), 15000, 1);
    std::printf("angle-only Pendulum, 15000 steps: lifted (M = 4) %.1f in %.1f s, vanilla %.1f in %.1f s\n",
                withFeatures.meanReturn, withFeatures.seconds, withoutFeatures.meanReturn,
                withoutFeatures.seconds);
    EXPECT_GE(withFeatures.meanReturn, -400.0);
    EXPECT_LE(withoutFeatures.meanReturn, -800.0);
}

// The default standardisation (StateLifterSettings{}: running statistics, raw storage, standardised at
// sampling) on Pendulum's raw observation, three training seeds.  With the statistics applied before storage
// (the old default) the issue measured -1228, -576 and -585 for seeds 1-3, against about -146 without
// standardisation.
TEST(SacLearning, PendulumSwingUpWithTheDefaultStandardisation) {
    ASSERT_EQ(StateLifterSettings{}.standardisation, Standardisation::running);
    for (const std::uint64_t seed : {1, 2, 3}) {
        Pendulum env;
        const LearningRun run =
            learn(env, StateLifter(3, 1, StateLifterSettings::vanilla()), zooSettings(64, 128), 10000, seed);
        std::printf("Pendulum, default standardisation, seed %d: mean evaluation return %.1f in %.1f s\n",
                    int(seed), run.meanReturn, run.seconds);
        EXPECT_GE(run.meanReturn, -250.0) << "seed " << seed;
    }
}

// The scalar LQR x' = x + u + w (rl/LinearQuadratic.hpp), gamma 0.97, observed through the vanilla state with
// the default (running) standardisation, against the Riccati policy's return on the same 100 evaluation
// episodes (same starts, same noise): the optimum, -2.798.
double riccatiReturn(LinearQuadratic& env, double gamma, int nEpisodes, std::uint64_t seed) {
    const double k = LinearQuadratic::riccatiGain(gamma);
    double total = 0.0;
    for (int e = 0; e < nEpisodes; ++e) {
        double x = env.reset(deriveSeed(seed, std::uint64_t(e)))[0];
        for (bool over = false; !over;) {
            // The clip |u| <= 2 would bind only for |x| > 2 / K ≈ 3.3, beyond the starts (|x0| <= 2) and the
            // decaying trajectories: the unclipped Riccati policy is the optimum here.
            EXPECT_LT(k * std::abs(x), 2.0);
            const StepResult step = env.step(Eigen::VectorXd::Constant(1, -k * x / 2.0));
            total += step.reward;
            x = step.observation[0];
            over = step.truncated;
        }
    }
    return total / nEpisodes;
}

// The zoo settings with gamma 0.97 and batch 256; `steps` per training seed.  Measured (100 evaluation
// episodes): 10 000 steps, seeds 1-3: 1.7, 23 and 4.6 % below the optimum; 20 000 steps: 1.5, 5.6, 1.5 %.
// Without standardisation, 10 000 steps: 410, 7.9, 8.8 %.  Window standardisation (30 rows) cannot learn it
// (-312 at 10 000 steps, seed 1): z-scoring over the window throws away where x is.
void expectNearRiccati(const std::vector<std::uint64_t>& seeds, long steps) {
    SacSettings s = zooSettings(64, 256);
    s.gamma = 0.97;
    LinearQuadratic env;
    const double optimum = riccatiReturn(env, s.gamma, 100, 2024);
    for (const std::uint64_t seed : seeds) {
        const LearningRun run = learn(env, StateLifter(1, 1, StateLifterSettings::vanilla()), s, steps, seed);
        std::printf(
            "LQR, %ld steps, seed %d: mean evaluation return %.4f (Riccati %.4f: %.1f %% worse) in %.1f s\n",
            steps, int(seed), run.meanReturn, optimum, 100.0 * (run.meanReturn / optimum - 1.0), run.seconds);
        EXPECT_GE(run.meanReturn, 1.1 * optimum) << "seed " << seed;
    }
}

TEST(SacLearning, LinearQuadraticRegulatorWithinTenPercentOfRiccati) {
    expectNearRiccati({1}, 10000);
}

TEST(ValidationSacLearning, LinearQuadraticRegulatorWithinTenPercentOfRiccatiForThreeSeeds) {
    expectNearRiccati({1, 2, 3}, 20000);
}

// rl-baselines3-zoo's benchmark: SAC on Pendulum-v1 after 20 000 steps, 256 x 256, lr 1e-3: -157 +- 89.
// Tianshou's own Pendulum test passes at -250.
TEST(ValidationSacLearning, PendulumMatchesTheRlZooBenchmark) {
    const LearningRun run = learnPendulum(zooSettings(256, 256), 20000, 1);
    RecordProperty("meanReturn", std::to_string(run.meanReturn));
    std::printf("Pendulum, 256x256, 20000 steps: mean evaluation return %.1f in %.1f s\n", run.meanReturn,
                run.seconds);
    EXPECT_GE(run.meanReturn, -250.0);
}

} // namespace
} // namespace dfdrl::rl
