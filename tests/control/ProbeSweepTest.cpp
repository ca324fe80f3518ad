// probeSweep: a reduced sweep end to end, re-runs that skip finished entries and resume the
// others, and errors that name the sweep dictionary's line.
#include <gtest/gtest.h>

#include "PlantCase.hpp"

using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

fs::path sweepCase(const std::string& name, const std::string& sweep) {
    const fs::path dir = copyOfDevelopedCase(name);
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 3");
    std::ofstream(dir / "constant/agentProperties")
        << "state: {type: dynamicFeature, history: 3}\nsac: {actorHidden: [8, 8], criticHidden: [8, 8], batchSize: 4, "
           "warmupSteps: 3}\ntraining: {episodes: 2, seed: 5}\n";
    std::ofstream(dir / "system/probeSweepDict") << sweep;
    return dir;
}

RunResult probeSweep(const fs::path& dir) {
    return run((binDir / "probeSweep").string() + " -case " + dir.string());
}

std::size_t summaryRows(const fs::path& dir) {
    const std::string text = readFile(dir / "sweep/summary.dat");
    std::size_t rows = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        rows += !line.empty() && line[0] != '#';
    return rows;
}

const char* reducedSweep = "layouts:\n  - {layout: L_III, theta: [60, 150]}\nstates: [dynamicFeature, vanilla]\n"
                           "parallel: 2\nevaluationActions: 3\n";

} // namespace

TEST(ProbeSweep, ReducedSweepTrainsEvaluatesAndTabulatesEveryEntry) {
    const fs::path dir = sweepCase("sweep", reducedSweep);
    RunResult r = probeSweep(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(summaryRows(dir), 4u) << readFile(dir / "sweep/summary.dat");
    const fs::path sub = dir / "sweep/L_III-theta150-vanilla-seed5";
    EXPECT_NE(readFile(dir / "sweep/summary.dat").find("L_III-theta150-vanilla-seed5\tL_III\ttheta 150\tvanilla\t5"),
              std::string::npos);
    // The sub-case shares the mesh and the stored state, and sees its own layout.
    EXPECT_TRUE(fs::is_symlink(sub / "constant/polyMesh"));
    EXPECT_TRUE(fs::is_symlink(sub / "4"));
    EXPECT_NE(readFile(sub / "constant/sensorProperties").find("150"), std::string::npos);
    EXPECT_NE(readFile(sub / "log.dfTrain").find("vanilla"), std::string::npos);

    // A second run has nothing to do; an entry without its result resumes from its checkpoint.
    r = probeSweep(dir);
    EXPECT_NE(r.output.find("4 finished before, 0 to run"), std::string::npos) << r.output;
    fs::remove(sub / "result.dat");
    r = probeSweep(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("resumed"), std::string::npos) << r.output;
    EXPECT_EQ(summaryRows(dir), 4u);
}

TEST(ProbeSweep, BadSweepsNameTheDictionaryLine) {
    fs::path dir = sweepCase("badSweep", "layouts:\n  - {layout: L_III, theta: [60, 400]}\n");
    RunResult r = probeSweep(dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("probeSweepDict:2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("400"), std::string::npos) << r.output;

    dir = sweepCase("badState", "layouts:\n  - {layout: L_I}\nstates: [dynamic]\n");
    r = probeSweep(dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("probeSweepDict:3"), std::string::npos) << r.output;

    dir = sweepCase("typoSweep", "layouts:\n  - {layout: L_I}\nrepeat: 2\n");
    r = probeSweep(dir);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("repeats"), std::string::npos) << r.output;
}
