// SAC reproduces, bit for bit, what it produced before the agents were put behind rl::Agent: the episode
// returns of a short Pendulum training and the FNV-1a hash of the bytes SacAgent::write() gives at its end.
// The reference numbers (tests/data/rl/sacPendulumReference.txt) say which commit and command wrote them.
#include <cstdio>
#include <fstream>

#include <fmt/ranges.h>

#include <gtest/gtest.h>

#include "../BuildFingerprint.hpp"
#include "rl/Checkpoint.hpp"
#include "rl/Pendulum.hpp"
#include "rl/SacAgent.hpp"
#include "rl/Training.hpp"

namespace dfdrl::rl {
namespace {

namespace fs = std::filesystem;

// Small networks and every path of the agent that the refactoring touches: two environments side by side,
// dynamic features with running standardisation (the state transform), 2-step returns (the collectors),
// automatic temperature, a buffer that wraps.
SacSettings referenceSettings() {
    SacSettings s;
    s.actorHidden = {16, 16};
    s.criticHidden = {16, 16};
    s.batchSize = 32;
    s.bufferSize = 1500;
    s.warmupSteps = 200;
    s.autoAlpha = true;
    s.nStep = 2;
    return s;
}

std::vector<std::string> referenceRun() {
    StateLifterSettings lifted;
    lifted.history = 2;
    StateLifter lifter(3, 1, lifted);
    SacAgent agent(lifter.stateSize(), 1, referenceSettings(), 11);
    Pendulum first, second;
    std::vector<std::string> lines;
    train(agent, std::vector<Environment*>{&first, &second}, lifter, {.maxEnvSteps = 4000, .seed = 3},
          [&](const EpisodeSummary& e) {
              lines.push_back(fmt::format("return {} {:.17g}", e.episode, e.episodeReturn));
          });

    const fs::path file = fs::path(DFDRL_BINARY_DIR) / "tests" / "rl" / "sacReference.agent";
    fs::create_directories(file.parent_path());
    BinaryWriter out(FileKind::checkpoint);
    agent.write(out);
    out.commit(file);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    lines.push_back(
        fmt::format("agentBytes {} fnv1a64 {:016x}", bytes.size(), fnv1a64(bytes.data(), bytes.size())));
    return lines;
}

std::vector<std::string> referenceLines() {
    std::ifstream in(fs::path(DFDRL_SOURCE_DIR) / "tests" / "data" / "rl" / "sacPendulumReference.txt");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
            lines.push_back(line);
    return lines;
}

TEST(SacReference, ReproducesTheReturnsAndTheAgentBytesOfTheReferenceRun) {
    std::vector<std::string> expected = referenceLines();
    if (!expected.empty() && expected.front().rfind("build ", 0) == 0) {
        if (expected.front() != test::buildFingerprint())
            GTEST_SKIP() << "the reference was recorded by '" << expected.front() << "', this is '"
                         << test::buildFingerprint() << "': its last bits need not be this build's";
        expected.erase(expected.begin());
    }
    const std::vector<std::string> actual = referenceRun();
    EXPECT_EQ(actual, expected) << "this run:\n" << fmt::format("{}", fmt::join(actual, "\n"));
}

} // namespace
} // namespace dfdrl::rl
