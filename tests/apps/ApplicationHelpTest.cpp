// Every built program (applications and benchmarks) shares the command line of core/Application:
// -help prints the usage and exits 0, bad options exit non-zero with a message.
#include <gtest/gtest.h>

#include <fstream>

#include "AppTestSupport.hpp"

using namespace dfdrl::test;

namespace {

bool isCompiledProgram(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in && magic[0] == 0x7f && magic[1] == 'E' && magic[2] == 'L' && magic[3] == 'F';
}

} // namespace

TEST(ApplicationHelp, EveryProgramPrintsItsUsageAndExitsZero) {
    int programs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(binDir)) {
        if (!entry.is_regular_file() || !isCompiledProgram(entry.path()))
            continue;
        ++programs;
        const RunResult r = run(entry.path().string() + " -help");
        EXPECT_EQ(r.status, 0) << entry.path().filename() << ":\n" << r.output;
        EXPECT_NE(r.output.find("Usage: " + entry.path().filename().string()), std::string::npos)
            << entry.path().filename() << ":\n"
            << r.output;
    }
    EXPECT_GE(programs, 10); // the applications and the benchmarks
}

TEST(ApplicationHelp, BenchmarksRefuseBadOptions) {
    const RunResult repeats = run((binDir / "sacUpdateBench").string() + " -repeats 0");
    EXPECT_NE(repeats.status, 0) << repeats.output;
    EXPECT_NE(repeats.output.find("option -repeats"), std::string::npos) << repeats.output;
    const RunResult threads = run((binDir / "sacUpdateBench").string() + " -threads 1.5");
    EXPECT_NE(threads.status, 0) << threads.output;
    EXPECT_NE(threads.output.find("option -threads: must be a whole number"), std::string::npos)
        << threads.output;
}

TEST(ApplicationHelp, WriteOpenFoamFieldsNeedsItsTarget) {
    const RunResult to = run((binDir / "writeOpenFoamFields").string() + " -case /nonexistent");
    EXPECT_NE(to.status, 0) << to.output;
    EXPECT_NE(to.output.find("option -to OPENFOAM_CASE is required"), std::string::npos) << to.output;
}
