// constant/agentProperties: values that would train nothing, or nonsense, are refused when read.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include "io/Dictionary.hpp"
#include "rl/AgentProperties.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;

namespace {

std::string errorReading(const std::string& sac) {
    return errorOf([&] {
        rl::AgentProperties::read(Dictionary::fromString("sac:\n" + sac, "constant/agentProperties"));
    });
}

} // namespace

TEST(AgentProperties, TheDefaultsRead) {
    EXPECT_NO_THROW(rl::AgentProperties::read(Dictionary::fromString("", "constant/agentProperties")));
}

TEST(AgentProperties, NonFiniteTargetEntropyIsRefused) {
    const std::string m = errorReading("  targetEntropy: .nan\n");
    EXPECT_NE(m.find("constant/agentProperties:2:sac.targetEntropy: expected a finite number"),
              std::string::npos)
        << m;
}

TEST(AgentProperties, LearningRatesAboveOneAreRefused) {
    const std::string m = errorReading("  actorLearningRate: 1e300\n");
    EXPECT_NE(
        m.find("constant/agentProperties:2:sac.actorLearningRate: value 1e+300 is outside the allowed range"),
        std::string::npos)
        << m;
}

TEST(AgentProperties, BatchLargerThanTheBufferIsRefused) {
    const std::string m = errorReading("  batchSize: 512\n  bufferSize: 100\n");
    EXPECT_NE(m.find("constant/agentProperties:2:sac.batchSize: batchSize 512 exceeds bufferSize 100"),
              std::string::npos)
        << m;
}

TEST(AgentProperties, BufferLargerThanTheMemoryIsRefusedBeforeAllocating) {
    const std::string m = errorReading("  bufferSize: 2000000000000\n");
    EXPECT_NE(
        m.find("constant/agentProperties:2:sac.bufferSize: bufferSize 2000000000000 does not fit in this "
               "machine's memory"),
        std::string::npos)
        << m;
}

TEST(AgentProperties, ThreadsAreAutoOrAWholeNumberFromOneTo1024) {
    const auto threads = [](const std::string& sac) {
        return rl::AgentProperties::read(Dictionary::fromString("sac:\n" + sac, "constant/agentProperties"))
            .sac.threads;
    };
    EXPECT_EQ(threads(""), std::nullopt);
    EXPECT_EQ(threads("  threads: auto\n"), std::nullopt);
    EXPECT_EQ(threads("  threads: 3\n"), 3);
    EXPECT_EQ(threads("  threads: 1024\n"), 1024);
    for (const std::string bad : {"0", "-2", "1.5", "two", "Auto", "1025"}) {
        const std::string m = errorReading("  gamma: 0.9\n  threads: " + bad + "\n");
        const std::string expected = fmt::format("constant/agentProperties:3:sac.threads: expected auto or a "
                                                 "whole number from 1 to 1024, found '{}'",
                                                 bad);
        EXPECT_NE(m.find(expected), std::string::npos) << m;
    }
}

TEST(AgentProperties, AnUnknownAlgorithmIsRefusedListingTheKnownOnes) {
    const std::string m = errorOf([] {
        rl::AgentProperties::read(
            Dictionary::fromString("training:\n  seed: 1\nalgorithm: TD3\n", "constant/agentProperties"));
    });
    EXPECT_NE(m.find("constant/agentProperties:3:algorithm"), std::string::npos) << m;
    for (const std::string& name : rl::agents().names())
        EXPECT_NE(m.find(name), std::string::npos) << m;
}
