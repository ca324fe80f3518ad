// The three standardisations of the state lifter (none, window, running), what the replay buffer stores with
// each, the agent's sampling-time transform, agentProperties' key, and files from before the modes.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "rl/AgentProperties.hpp"
#include "rl/Checkpoint.hpp"
#include "rl/Pendulum.hpp"
#include "rl/SacAgent.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;

Eigen::VectorXd one(double v) {
    return Eigen::VectorXd::Constant(1, v);
}

// An agent small enough to update in microseconds.
SacSettings small(int batchSize, long warmupSteps) {
    SacSettings s;
    s.actorHidden = s.criticHidden = {8};
    s.batchSize = batchSize;
    s.warmupSteps = warmupSteps;
    return s;
}

StateLifterSettings lifted(int history, Standardisation z) {
    StateLifterSettings s;
    s.history = history;
    s.sensorScale = 2.0;
    s.standardisation = z;
    return s;
}

TEST(Standardisation, WindowZScoresEachSensorOverTheStatesOwnRows) {
    StateLifter lifter(2, 1, lifted(3, Standardisation::window));
    Eigen::VectorXd obs(2);
    obs << 1.0, 7.0;
    // Right after reset every row is the first reading: a constant column, all zeros (sklearn's
    // StandardScaler).
    Eigen::VectorXd s = lifter.reset(obs);
    EXPECT_EQ(s.cwiseAbs().maxCoeff(), 0.0);
    obs << 4.0, 7.0;
    lifter.push(obs, one(0.5));
    obs << 7.0, 7.0;
    s = lifter.push(obs, one(-0.5));
    // Sensor 0's rows 1, 4, 7: mean 4, population std sqrt(6); sensor 1 constant; actions as they are.
    const double sd = std::sqrt(6.0);
    EXPECT_NEAR(s[0], 2.0 * (1.0 - 4.0) / sd, 1e-14);
    EXPECT_NEAR(s[3], 0.0, 1e-14);
    EXPECT_NEAR(s[6], 2.0 * (7.0 - 4.0) / sd, 1e-14);
    EXPECT_EQ(s[1], 0.0);
    EXPECT_EQ(s[5], 0.5);
    EXPECT_EQ(s[8], -0.5);
    // Stationary: shifting and scaling the readings changes nothing, and nothing is left to the buffer.
    StateLifter shifted(2, 1, lifted(3, Standardisation::window));
    for (const double v : {1.0, 4.0, 7.0}) {
        obs << 100.0 + 10.0 * v, 7.0;
        v == 1.0 ? shifted.reset(obs) : shifted.push(obs, one(v == 4.0 ? 0.5 : -0.5));
    }
    EXPECT_LT((shifted.state() - s).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(lifter.transform().identity());
    EXPECT_EQ(lifter.storedState(), s);
}

TEST(Standardisation, WindowNeedsTwoRows) {
    EXPECT_THROW(StateLifter(1, 1, lifted(1, Standardisation::window)), InputError);
}

TEST(Standardisation, RunningStoresRawReadingsAndTransformsWithTheStatisticsOfNow) {
    StateLifter lifter(1, 1, lifted(2, Standardisation::running));
    lifter.reset(one(1.0));
    lifter.push(one(3.0), one(0.25));
    // Stored: the raw readings and the actions.
    EXPECT_EQ(lifter.storedState(), (Eigen::VectorXd(4) << 1.0, 0.0, 3.0, 0.25).finished());
    // The state: sensorScale (s - mean) / sd with mean 2 and sample sd sqrt(2), the actions unchanged.
    const double sd = std::sqrt(2.0);
    const Eigen::VectorXd s = lifter.state();
    EXPECT_NEAR(s[0], 2.0 * (1.0 - 2.0) / sd, 1e-14);
    EXPECT_NEAR(s[2], 2.0 * (3.0 - 2.0) / sd, 1e-14);
    EXPECT_EQ(s[3], 0.25);
    EXPECT_EQ(lifter.transform().apply(lifter.storedState()), s);
}

// The defect of the old default: the buffer held states scaled with the statistics of the moment they were
// stored.  Now it holds the raw readings, whatever the statistics did since.
TEST(Standardisation, TheReplayBufferHoldsRawObservationsWithTheDefault) {
    SacAgent agent(3, 1, small(16, 50), 4);
    StateLifter lifter(3, 1, StateLifterSettings::vanilla()); // the default standardisation
    Pendulum env;
    train(agent, env, lifter, {.maxEpisodes = 2, .seed = 3});
    ASSERT_EQ(agent.buffer().size(), 400);
    for (long k = 0; k < agent.buffer().size(); ++k) {
        const Eigen::VectorXd s = agent.buffer().at(k).state;
        // (cos, sin, thetaDot) as the pendulum gives them (in float32).
        EXPECT_NEAR(s[0] * s[0] + s[1] * s[1], 1.0, 1e-5) << k;
        EXPECT_LE(std::abs(s[2]), 8.0) << k;
    }
    // Consecutive transitions chain: the next state of one is the state of the next.
    EXPECT_EQ(agent.buffer().at(10).nextState, agent.buffer().at(11).state);
}

TEST(Standardisation, MinibatchesAreTransformedAsTheyAreSampled) {
    // One agent stores raw states and is told the transform; a twin stores the transformed states.  With
    // dyadic numbers both see bit-identical minibatches, so their networks stay identical.
    SacAgent raw(2, 1, small(8, 0), 7), transformed(2, 1, small(8, 0), 7);
    const StateTransform t{(Eigen::VectorXd(2) << 1.0, -2.0).finished(),
                           (Eigen::VectorXd(2) << 0.5, 4.0).finished()};
    raw.setStateTransform(t);
    Rng rng(1);
    for (int k = 0; k < 32; ++k) {
        Transition stored{
            Eigen::VectorXd(2), one(rng.uniform(-1, 1)), double(k % 3), Eigen::VectorXd(2), false, 1};
        stored.state << k % 4, k % 5;
        stored.nextState << (k + 1) % 4, (k + 1) % 5;
        raw.remember(stored);
        transformed.remember(
            {t.apply(stored.state), stored.action, stored.reward, t.apply(stored.nextState), false, 1});
    }
    for (int k = 0; k < 5; ++k) {
        raw.update();
        transformed.update();
    }
    EXPECT_EQ(raw.networks().critic(0).parameters(), transformed.networks().critic(0).parameters());
    EXPECT_EQ(raw.actor().network().parameters(), transformed.actor().network().parameters());
}

TEST(Standardisation, AgentPropertiesNamesTheModeAndMapsTheOldBoolean) {
    const auto read = [](const std::string& state) {
        return AgentProperties::read(Dictionary::fromString("state: {" + state + "}\n", "agentProperties"));
    };
    EXPECT_EQ(read("").lifter.standardisation, Standardisation::running);
    EXPECT_EQ(read("standardisation: window").lifter.standardisation, Standardisation::window);
    EXPECT_EQ(read("standardisation: none").lifter.standardisation, Standardisation::none);
    EXPECT_EQ(read("standardise: true").lifter.standardisation, Standardisation::running);
    EXPECT_EQ(read("standardise: false").lifter.standardisation, Standardisation::none);
    const auto message = [&](const std::string& state) {
        try {
            read(state);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string unknown = message("standardisation: zscore");
    EXPECT_NE(unknown.find("agentProperties:1"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("none"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("window"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("running"), std::string::npos) << unknown;
    EXPECT_NE(message("standardise: true, standardisation: none").find("not both"), std::string::npos);
    EXPECT_NE(message("type: vanilla, standardisation: window").find("history"), std::string::npos);
}

TEST(Standardisation, TheNanGuardNamesTheUpdateAndTheQuantity) {
    SacAgent agent(1, 1, small(4, 0), 1);
    for (int k = 0; k < 4; ++k)
        agent.remember({one(k), one(0.0), std::nan(""), one(k + 1), false, 1}); // a reward gone wrong
    try {
        agent.update();
        ADD_FAILURE() << "no DivergenceError";
    } catch (const DivergenceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("SAC update 1"), std::string::npos) << what;
        EXPECT_NE(what.find("criticLoss1 = nan"), std::string::npos) << what;
    }
}

class PolicyFiles : public ::testing::TestWithParam<Standardisation> {};

// The mode and the statistics travel with the policy: the state after loading is the state before.
TEST_P(PolicyFiles, CarryTheStandardisationSoThatTheLoadedPolicySeesTheSameStates) {
    StateLifter lifter(1, 1, lifted(3, GetParam()));
    lifter.reset(one(1.0));
    for (const double v : {4.0, -2.0, 8.0})
        lifter.push(one(v), one(0.5));
    Rng rng(2);
    const GaussianActor<Real> actor(lifter.stateSize(), 1, {8}, rng);
    const fs::path file =
        fs::path(DFDRL_BINARY_DIR) / "tests" / "rl" / ("policy-" + standardisationName(GetParam()));
    fs::create_directories(file.parent_path());
    writePolicy(file, actor, lifter);
    Policy policy = readPolicy(file);
    EXPECT_EQ(policy.lifter.settings().standardisation, GetParam());
    EXPECT_FALSE(policy.lifter.legacyStandardised());
    for (StateLifter* l : {&lifter, &policy.lifter}) {
        l->setFrozen(true);
        l->reset(one(3.0));
        l->push(one(5.0), one(-0.25));
    }
    EXPECT_EQ(policy.lifter.push(one(6.0), one(0.75)), lifter.push(one(6.0), one(0.75)));
}

INSTANTIATE_TEST_SUITE_P(Standardisation, PolicyFiles,
                         ::testing::Values(Standardisation::none, Standardisation::window,
                                           Standardisation::running),
                         [](const auto& info) { return standardisationName(info.param); });

// Files written before the standardisation modes stored a byte 1 for 'standardise: true'.
class LegacyFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(DFDRL_BINARY_DIR) / "tests" / "rl" / "LegacyFiles";
        fs::create_directories(dir_);
    }
    // The state lifter section as the old writer made it: one sensor seen as 1 and 3 (mean 2, m2 2).
    static void writeLegacyLifter(BinaryWriter& out, int history) {
        out.beginSection("stateLifter");
        out.write<std::int32_t>(1);
        out.write<std::int32_t>(1);
        out.write<std::int32_t>(history);
        out.write(2.0);             // sensorScale
        out.write(1.0);             // actionScale
        out.write<std::uint8_t>(1); // includeActions
        out.write<std::uint8_t>(1); // standardise: true
        out.write<std::uint8_t>(0); // frozen
        out.write<std::int64_t>(2);
        const Eigen::VectorXd two = Eigen::VectorXd::Constant(1, 2.0);
        out.writeMatrix(two); // mean
        out.writeMatrix(two); // m2
        out.endSection();
    }
    fs::path dir_;
};

TEST_F(LegacyFiles, AnOldPolicyActsAsItDidWithRunningStatistics) {
    Rng rng(3);
    const GaussianActor<Real> actor(4, 1, {8}, rng);
    BinaryWriter out(FileKind::policy);
    out.beginSection("policySizes");
    out.write<std::int32_t>(3);
    for (const int n : actor.network().layerSizes())
        out.write<std::int32_t>(n);
    out.endSection();
    out.beginSection("actor");
    actor.network().write(out);
    out.endSection();
    writeLegacyLifter(out, 2);
    out.commit(dir_ / "policy");

    Policy policy = readPolicy(dir_ / "policy");
    EXPECT_EQ(policy.lifter.settings().standardisation, Standardisation::running);
    EXPECT_TRUE(policy.lifter.legacyStandardised());
    // The old state: sensorScale (s - mean) / sd, mean 2, sd sqrt(2).
    const Eigen::VectorXd s = policy.lifter.reset(one(5.0));
    EXPECT_NEAR(s[0], 2.0 * 3.0 / std::sqrt(2.0), 1e-14);
    EXPECT_NEAR(s[2], s[0], 1e-14);
    EXPECT_EQ(policy.actor.network().parameters(), actor.network().parameters());
}

TEST_F(LegacyFiles, AnOldStandardisedCheckpointIsRefusedWithTheReason) {
    SacAgent agent(4, 1, small(4, 0), 1);
    BinaryWriter out(FileKind::checkpoint);
    writeLegacyLifter(out, 2);
    agent.write(out);
    out.commit(dir_ / "checkpoint");

    StateLifter lifter(1, 1, lifted(2, Standardisation::running));
    try {
        readCheckpoint(dir_ / "checkpoint", agent, lifter);
        ADD_FAILURE() << "no IOError";
    } catch (const IOError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find((dir_ / "checkpoint").string()), std::string::npos) << what;
        EXPECT_NE(what.find("standardise: true"), std::string::npos) << what;
        EXPECT_NE(what.find("cannot be resumed"), std::string::npos) << what;
    }
}

} // namespace
} // namespace dfdrl::rl
