#include "rl/Checkpoint.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "rl/Pendulum.hpp"
#include "rl/SacAgent.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;

// A small agent on Pendulum: a buffer of 500 wraps within the 6 episodes (1200 steps) of the resume test.
SacSettings smallSettings() {
    SacSettings s;
    s.actorHidden = {16, 16};
    s.criticHidden = {16, 16};
    s.batchSize = 32;
    s.bufferSize = 500;
    s.warmupSteps = 100;
    s.autoAlpha = true;
    s.nStep = 2;
    return s;
}

StateLifter pendulumLifter() {
    StateLifterSettings s;
    s.history = 2; // dynamic features, with the action columns and running standardisation
    return StateLifter(3, 1, s);
}
const int stateSize = 2 * (3 + 1);

class CheckpointTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(DFDRL_BINARY_DIR) / "tests" / "rl" /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    static std::string bytes(const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    static void writeBytes(const fs::path& file, const std::string& b) {
        std::ofstream(file, std::ios::binary).write(b.data(), std::streamsize(b.size()));
    }
    // The IOError's message, which must name the file.
    template <class F> static std::string ioErrorOf(F&& f, const fs::path& file) {
        try {
            f();
        } catch (const IOError& e) {
            EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
            return e.what();
        }
        ADD_FAILURE() << "no IOError";
        return {};
    }
    fs::path dir_;
};

TEST_F(CheckpointTest, ResumedTrainingIsBitIdenticalToAnUninterruptedOne) {
    const TrainSettings settings{.maxEnvSteps = 1200, .seed = 77};
    Pendulum env;

    SacAgent straight(stateSize, 1, smallSettings(), 5);
    StateLifter straightLifter = pendulumLifter();
    train(straight, env, straightLifter, settings);

    SacAgent first(stateSize, 1, smallSettings(), 5);
    StateLifter firstLifter = pendulumLifter();
    train(first, env, firstLifter, {.maxEnvSteps = 600, .seed = 77});
    writeCheckpoint(dir_ / "half.ckpt", first, firstLifter);
    EXPECT_FALSE(fs::exists(dir_ / "half.ckpt.tmp"));

    SacAgent resumed(stateSize, 1, smallSettings(), 999); // another seed: everything must come from the file
    StateLifter resumedLifter = pendulumLifter();
    readCheckpoint(dir_ / "half.ckpt", resumed, resumedLifter);
    EXPECT_EQ(resumed.counters().envSteps, 600);
    EXPECT_EQ(resumed.buffer().size(), 500);
    train(resumed, env, resumedLifter, settings);

    EXPECT_EQ(resumed.counters().updates, straight.counters().updates);
    EXPECT_EQ(resumed.networks().actor().network().parameters(),
              straight.networks().actor().network().parameters());
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(resumed.networks().critic(i).parameters(), straight.networks().critic(i).parameters());
        EXPECT_EQ(resumed.networks().targetCritic(i).parameters(),
                  straight.networks().targetCritic(i).parameters());
    }
    EXPECT_EQ(resumed.alpha(), straight.alpha());
    // And everything else (Adam moments, buffer, generator, lifter statistics): the files are identical.
    writeCheckpoint(dir_ / "straight.ckpt", straight, straightLifter);
    writeCheckpoint(dir_ / "resumed.ckpt", resumed, resumedLifter);
    EXPECT_TRUE(bytes(dir_ / "straight.ckpt") == bytes(dir_ / "resumed.ckpt"));
}

TEST_F(CheckpointTest, TruncatedCorruptedMissingOrWrongKindFilesAreIOErrorsNamingTheFile) {
    SacAgent agent(stateSize, 1, smallSettings(), 1);
    StateLifter lifter = pendulumLifter();
    Pendulum env;
    train(agent, env, lifter, {.maxEpisodes = 1});
    const fs::path good = dir_ / "good.ckpt";
    writeCheckpoint(good, agent, lifter);
    const std::string b = bytes(good);

    const fs::path truncated = dir_ / "truncated.ckpt";
    writeBytes(truncated, b.substr(0, b.size() / 2));
    EXPECT_NE(ioErrorOf([&] { readCheckpoint(truncated, agent, lifter); }, truncated).find("truncated"),
              std::string::npos);

    const fs::path corrupted = dir_ / "corrupted.ckpt";
    std::string flipped = b;
    flipped[flipped.size() / 2] ^= 0x10;
    writeBytes(corrupted, flipped);
    EXPECT_NE(ioErrorOf([&] { readCheckpoint(corrupted, agent, lifter); }, corrupted).find("checksum"),
              std::string::npos);

    const fs::path tiny = dir_ / "tiny.ckpt";
    writeBytes(tiny, b.substr(0, 10));
    ioErrorOf([&] { readCheckpoint(tiny, agent, lifter); }, tiny);

    const fs::path missing = dir_ / "missing.ckpt";
    ioErrorOf([&] { readCheckpoint(missing, agent, lifter); }, missing);

    const fs::path policy = dir_ / "agent.policy";
    writePolicy(policy, agent.actor(), lifter);
    EXPECT_NE(ioErrorOf([&] { readCheckpoint(policy, agent, lifter); }, policy).find("not a checkpoint"),
              std::string::npos);
}

TEST_F(CheckpointTest, CheckpointOfAnotherSizeIsAnIOErrorStatingBothSizes) {
    SacAgent agent(stateSize, 1, smallSettings(), 1);
    StateLifter lifter = pendulumLifter();
    writeCheckpoint(dir_ / "a.ckpt", agent, lifter);
    SacAgent other(
        stateSize, 1,
        [] {
            SacSettings s = smallSettings();
            s.criticHidden = {16, 8};
            return s;
        }(),
        1);
    const std::string message =
        ioErrorOf([&] { readCheckpoint(dir_ / "a.ckpt", other, lifter); }, dir_ / "a.ckpt");
    EXPECT_NE(message.find("9 x 16 x 16 x 1"), std::string::npos) << message;
    EXPECT_NE(message.find("9 x 16 x 8 x 1"), std::string::npos) << message;
}

// Checkpoints from before the algorithm was recorded are SAC's: they resume a SAC agent as before.
TEST_F(CheckpointTest, ACheckpointWithoutTheAlgorithmRecordIsSacs) {
    Pendulum env;
    SacAgent agent(stateSize, 1, smallSettings(), 1);
    StateLifter lifter = pendulumLifter();
    train(agent, env, lifter, {.maxEpisodes = 1});
    BinaryWriter out(FileKind::checkpoint); // the layout of the earlier versions
    out.beginSection("stateLifter");
    lifter.write(out);
    out.endSection();
    agent.write(out);
    out.commit(dir_ / "old.ckpt");
    SacAgent resumed(stateSize, 1, smallSettings(), 2);
    StateLifter resumedLifter = pendulumLifter();
    readCheckpoint(dir_ / "old.ckpt", resumed, resumedLifter);
    EXPECT_EQ(resumed.counters().envSteps, agent.counters().envSteps);
    EXPECT_EQ(resumed.actor().network().parameters(), agent.actor().network().parameters());
}

TEST_F(CheckpointTest, PolicyFileRoundTripGivesTheSameActions) {
    SacAgent agent(stateSize, 1, smallSettings(), 2);
    StateLifter lifter = pendulumLifter();
    Pendulum env;
    train(agent, env, lifter, {.maxEpisodes = 2});
    writePolicy(dir_ / "p.policy", agent.actor(), lifter);
    const Policy policy = readPolicy(dir_ / "p.policy", 3, 1);
    EXPECT_TRUE(policy.lifter.frozen());
    EXPECT_EQ(policy.lifter.mean(), lifter.mean());
    EXPECT_EQ(policy.actor.network().parameters(), agent.actor().network().parameters());
    EXPECT_EQ(evaluate(policy.actor, env, policy.lifter, 2, 3), evaluate(agent.actor(), env, lifter, 2, 3));
}

TEST_F(CheckpointTest, PolicyForAnotherObservationSizeIsAClearError) {
    SacAgent agent(stateSize, 1, smallSettings(), 2);
    StateLifter lifter = pendulumLifter(); // 3 observations
    writePolicy(dir_ / "p.policy", agent.actor(), lifter);

    try {
        readPolicy(dir_ / "p.policy", 4, 1);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("p.policy"), std::string::npos) << m;
        EXPECT_NE(m.find("trained for 3 observations"), std::string::npos) << m;
        EXPECT_NE(m.find("has 4 observations"), std::string::npos) << m;
    }

    StateLifterSettings s;
    s.history = 2;
    StateLifter fourSensors(4, 1, s);
    SacAgent bigger(fourSensors.stateSize(), 1, smallSettings(), 2);
    EXPECT_THROW(loadPolicy(dir_ / "p.policy", bigger, fourSensors), InputError);

    SacAgent same(stateSize, 1, smallSettings(), 3);
    StateLifter sameLifter = pendulumLifter();
    loadPolicy(dir_ / "p.policy", same, sameLifter);
    EXPECT_EQ(same.actor().network().parameters(), agent.actor().network().parameters());
}

} // namespace
} // namespace dfdrl::rl

namespace dfdrl::rl {
namespace {

// Two environments side by side: the run is reproducible (threads do not change it), every
// episode is reported once, in order, and both environments were used.
TEST(ParallelTraining, SideBySideEnvironmentsGiveAReproducibleRun) {
    const auto runOnce = [](std::vector<EpisodeSummary>& episodes) {
        Pendulum a({}, 1), b({}, 2);
        SacAgent agent(stateSize, 1, smallSettings(), 5);
        StateLifter lifter = pendulumLifter();
        train(agent, std::vector<Environment*>{&a, &b}, lifter, {.maxEpisodes = 4, .seed = 9},
              [&](const EpisodeSummary& s) { episodes.push_back(s); });
        return agent.act(Eigen::VectorXd::Constant(stateSize, 0.3));
    };
    std::vector<EpisodeSummary> first, second;
    const Eigen::VectorXd actionA = runOnce(first), actionB = runOnce(second);
    EXPECT_EQ(actionA, actionB);
    ASSERT_EQ(first.size(), 4u);
    for (std::size_t k = 0; k < first.size(); ++k) {
        EXPECT_EQ(first[k].episode, static_cast<long>(k));
        EXPECT_EQ(first[k].environment, static_cast<int>(k % 2));
        EXPECT_EQ(first[k].length, 200);
        EXPECT_EQ(first[k].episodeReturn, second[k].episodeReturn);
    }
    EXPECT_EQ(first.back().envSteps, 800);
    EXPECT_NE(first[0].episodeReturn, first[1].episodeReturn); // different start states
}

} // namespace
} // namespace dfdrl::rl
