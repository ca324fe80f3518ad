// probeSweep: a reduced sweep end to end, re-runs that skip finished entries and resume the
// others, entries run apart and collected, and errors that name the sweep dictionary's line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../control/PlantCase.hpp"
#include "core/Version.hpp"
#include "drl/ProbeSweep.hpp"
#include "postProcessing/ForceSummary.hpp"
#include "rl/AgentProperties.hpp"

#include <thread>

#include <fmt/format.h>

using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

fs::path sweepCase(const std::string& name, const std::string& sweep) {
    const fs::path dir = copyOfDevelopedCase(name);
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 3");
    std::ofstream(dir / "constant/agentProperties")
        << "state: {type: dynamicFeature, history: 3}\nsac: {actorHidden: [8, 8], criticHidden: [8, 8], "
           "batchSize: 4, "
           "warmupSteps: 3}\ntraining: {episodes: 2, seed: 5}\n";
    std::ofstream(dir / "system/probeSweepDict") << sweep;
    return dir;
}

RunResult probeSweep(const fs::path& dir, const std::string& options = "") {
    return run((binDir / "probeSweep").string() + " -case " + dir.string() + " " + options);
}

std::size_t summaryRows(const fs::path& dir) {
    const std::string text = readFile(dir / "sweep/summary.dat");
    std::size_t rows = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        rows += !line.empty() && line[0] != '#';
    return rows;
}

const char* reducedSweep =
    "layouts:\n  - {layout: L_III, theta: [60, 150]}\nstates: [dynamicFeature, vanilla]\n"
    "parallel: 2\nevaluationActions: 3\n";

} // namespace

TEST(ProbeSweep, ReducedSweepTrainsEvaluatesAndTabulatesEveryEntry) {
    const fs::path dir = sweepCase("sweep", reducedSweep);
    RunResult r = probeSweep(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(summaryRows(dir), 4u) << readFile(dir / "sweep/summary.dat");
    const fs::path sub = dir / "sweep/L_III-theta150-vanilla-seed5";
    EXPECT_NE(readFile(dir / "sweep/summary.dat")
                  .find("L_III-theta150-vanilla-seed5\tL_III\ttheta 150\tvanilla\t5"),
              std::string::npos);
    // The row carries dfEval's lift and the jets' change between actions, from the entry's forceSummary.dat.
    {
        const std::string text = readFile(dir / "sweep/summary.dat");
        const std::size_t at = text.find("L_III-theta150-vanilla-seed5\t");
        ASSERT_NE(at, std::string::npos) << text;
        std::vector<std::string> fields;
        std::istringstream row(text.substr(at, text.find('\n', at) - at));
        for (std::string field; std::getline(row, field, '\t');)
            fields.push_back(field);
        ASSERT_EQ(fields.size(), 12u) << text;
        const std::map<std::string, double> evaluation =
            dfdrl::readForceSummaryEntries(sub / "results/forceSummary.dat");
        const double meanCl = evaluation.at("meanCl"), stdCl = evaluation.at("stdCl");
        const double change = evaluation.at("meanAbsChangeQstar_jet1");
        EXPECT_NEAR(std::stod(fields[9]), meanCl, 1e-5 * (1 + std::abs(meanCl))) << text;
        EXPECT_NEAR(std::stod(fields[10]), stdCl, 1e-5 * stdCl) << text;
        EXPECT_NEAR(std::stod(fields[11]), change, 1e-5 * change) << text;
    }
    // The sub-case shares the mesh and the stored state, and sees its own layout.
    EXPECT_TRUE(fs::is_symlink(sub / "constant/polyMesh"));
    EXPECT_TRUE(fs::is_symlink(sub / "4"));
    EXPECT_NE(readFile(sub / "constant/sensorProperties").find("150"), std::string::npos);
    EXPECT_NE(readFile(sub / "log.dfTrain").find("vanilla"), std::string::npos);
    // Two trainings at a time share the cores: each agent updates on half of them.
    const int half = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / 2);
    EXPECT_NE(r.output.find(fmt::format("2 at a time, {} thread(s) per agent update", half)),
              std::string::npos)
        << r.output;
    EXPECT_NE(readFile(sub / "log.dfTrain").find(fmt::format(", {} thread(s) per update", half)),
              std::string::npos)
        << readFile(sub / "log.dfTrain");
    // Its results folder is complete on its own: numbers, curves, policy, dfEval's summary, settings.
    for (const char* file : {"result.dat", "learningCurve.dat", "policy", "forceSummary.dat", "psd.dat",
                             "log.dfEval", "settings/constant/agentProperties",
                             "settings/constant/sensorProperties", "settings/system/controlDict"})
        EXPECT_TRUE(fs::exists(sub / "results" / file)) << file;
    EXPECT_NE(readFile(sub / "results/result.dat").find("state: vanilla"), std::string::npos);
    // and says which code made it
    EXPECT_NE(
        readFile(sub / "results/result.dat").find(std::string("build: \"") + dfdrl::buildVersion() + "\""),
        std::string::npos);

    // A second run has nothing to do; an entry without its result resumes from its checkpoint.
    r = probeSweep(dir);
    EXPECT_NE(r.output.find("4 finished before, 0 to run"), std::string::npos) << r.output;
    fs::remove_all(sub / "results");
    r = probeSweep(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("resumed"), std::string::npos) << r.output;
    EXPECT_EQ(summaryRows(dir), 4u);
    // The resumed training appended to its log: the first run's is still there.
    const std::string log = readFile(sub / "log.dfTrain");
    const std::size_t first = log.find("dfdrl dfTrain");
    ASSERT_NE(first, std::string::npos) << log;
    EXPECT_NE(log.find("dfdrl dfTrain", first + 1), std::string::npos) << log;
}

TEST(ProbeSweep, EntriesRunApartAndCollectedGiveTheLocalSweepsSummary) {
    const char* sweep =
        "layouts:\n  - {layout: L_III, theta: [60, 150]}\nparallel: 2\nevaluationActions: 3\n";
    const fs::path local = sweepCase("local", sweep);
    const fs::path first = sweepCase("first", sweep), second = sweepCase("second", sweep);
    const fs::path collected = sweepCase("collected", sweep);

    RunResult r = probeSweep(first, "-list -noBanner");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "1\tL_III-theta60-DF-seed5\tto run\n2\tL_III-theta150-DF-seed5\tto run\n");

    r = probeSweep(local);
    ASSERT_EQ(r.status, 0) << r.output;
    // Each entry in its own copy of the case (two machines): the first as machine 1 of 2 of
    // etc/slurm/probeSweepHosts.sh (which runs -entry 1), the other by name.
    r = run("PATH=" + binDir.string() + ":$PATH " +
            (fs::path(DFDRL_SOURCE_DIR) / "etc/slurm/probeSweepHosts.sh").string() + " " + first.string() +
            " 1 2");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("L_III-theta60-DF-seed5"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("L_III-theta150-DF-seed5"), std::string::npos) << r.output;
    r = probeSweep(second, "-entry L_III-theta150-DF-seed5");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(probeSweep(second, "-list -noBanner").output,
              "1\tL_III-theta60-DF-seed5\tto run\n2\tL_III-theta150-DF-seed5\tfinished\n");

    r = probeSweep(collected, "-collect");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("missing: L_III-theta60-DF-seed5"), std::string::npos) << r.output;
    EXPECT_EQ(summaryRows(collected), 0u);
    for (const auto& [from, entry] :
         {std::pair{first, "L_III-theta60-DF-seed5"}, {second, "L_III-theta150-DF-seed5"}}) {
        fs::create_directories(collected / "sweep" / entry);
        fs::copy(from / "sweep" / entry / "results", collected / "sweep" / entry / "results",
                 fs::copy_options::recursive);
    }
    r = probeSweep(collected, "-collect");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(readFile(collected / "sweep/summary.dat"), readFile(local / "sweep/summary.dat"));
    EXPECT_EQ(summaryRows(collected), 2u);

    // Results that ran with other settings than the sweep's are refused, naming the entry, file and key.
    substituteInFile(collected / "constant/agentProperties", "batchSize: 4", "batchSize: 8");
    r = probeSweep(collected, "-collect");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("L_III-theta60-DF-seed5"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("agentProperties"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("sac.batchSize: 4 against 8"), std::string::npos) << r.output;
    // ... and so is a local run over them, before it trains anything, even of another entry.
    r = probeSweep(collected);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("sac.batchSize"), std::string::npos) << r.output;
    fs::remove_all(collected / "sweep/L_III-theta150-DF-seed5");
    r = probeSweep(collected, "-entry L_III-theta150-DF-seed5");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("sweep entry L_III-theta60-DF-seed5 has other settings"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(collected / "sweep/L_III-theta150-DF-seed5/training")) << "it trained first";

    r = probeSweep(collected, "-entry L_III-theta90-DF-seed5");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("its entries are: L_III-theta60-DF-seed5, L_III-theta150-DF-seed5"),
              std::string::npos)
        << r.output;
    r = probeSweep(collected, "-entry 3");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("entries 1 to 2"), std::string::npos) << r.output;
    for (const fs::path& d : {local, first, second, collected})
        fs::remove_all(d);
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

TEST(ProbeSweep, LayoutItemsNarrowTheStatesAndRepeats) {
    // the sensor study's shape: L_III with DF only and two seeds at one angle, the rest of the sweep's
    const fs::path dir =
        sweepCase("itemSettings", "layouts:\n  - {layout: L_III, theta: [150], repeats: 2, "
                                  "states: [dynamicFeature]}\n  - {layout: L_II, N: [4, 8]}\n"
                                  "states: [dynamicFeature, vanilla]\n");
    const RunResult r = probeSweep(dir, "-list -noBanner");
    ASSERT_EQ(r.status, 0) << r.output;
    std::vector<std::string> names;
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);) // number, name, status: tab-separated
        names.push_back(line.substr(line.find('\t') + 1, line.rfind('\t') - line.find('\t') - 1));
    EXPECT_EQ(names, (std::vector<std::string>{"L_III-theta150-DF-seed5", "L_III-theta150-DF-seed6",
                                               "L_II-N4-DF-seed5", "L_II-N4-vanilla-seed5",
                                               "L_II-N8-DF-seed5", "L_II-N8-vanilla-seed5"}));

    fs::path bad =
        sweepCase("itemBadState", "layouts:\n  - {layout: L_I}\n  - {layout: L_II, N: 4, states: [df]}\n");
    RunResult e = probeSweep(bad, "-list");
    EXPECT_NE(e.status, 0);
    EXPECT_NE(e.output.find("probeSweepDict:3"), std::string::npos) << e.output;
    EXPECT_NE(e.output.find("'df'"), std::string::npos) << e.output;

    bad = sweepCase("itemTwice", "layouts:\n  - {layout: L_II, N: [4]}\n  - {layout: L_II, N: [4, 8]}\n");
    e = probeSweep(bad, "-list");
    EXPECT_NE(e.status, 0);
    EXPECT_NE(e.output.find("probeSweepDict:3"), std::string::npos) << e.output;
    EXPECT_NE(e.output.find("L_II-N4-DF-seed5 a second time"), std::string::npos) << e.output;
}

TEST(ProbeSweep, ListValuedKeysOfAPatchProbeLayoutAreNotSwept) {
    // patches, points and names are lists of the one layout, as wallPatches and centre are
    const fs::path dir = sweepCase(
        "patchProbes", "layouts:\n  - {layout: patchProbes, patches: [cylinder], points: [[0.25, 0.2, 0], "
                       "[0.15, 0.2, 0]], names: [rear, front]}\n  - {layout: L_III, theta: [150, 160]}\n");
    const dfdrl::SweepPlan plan = dfdrl::SweepPlan::read(dir);
    ASSERT_EQ(plan.entries.size(), 3u);
    EXPECT_EQ(plan.entries[0].name, "patchProbes-DF-seed5");
    EXPECT_EQ(plan.entries[0].parameter, "");
    EXPECT_NE(plan.entries[0].sensorYaml.find("names: [rear, front]"), std::string::npos)
        << plan.entries[0].sensorYaml;
    EXPECT_EQ(plan.entries[2].name, "L_III-theta160-DF-seed5");
    fs::remove_all(dir);
}

TEST(ProbeSweep, AgentKeysOfTheSweepAreLaidOverEveryEntrysAgentProperties) {
    // the lift study's shape: the case's agent with one setting changed for the whole sweep
    const char* sweep = "layouts:\n  - {layout: L_III, theta: [150]}\nevaluationActions: 3\n"
                        "agent:\n  sac: {autoAlpha: true, alpha: 0.05}\n";
    const fs::path dir = sweepCase("agentOverlay", sweep);
    RunResult r = probeSweep(dir);
    ASSERT_EQ(r.status, 0) << r.output;
    const fs::path sub = dir / "sweep/L_III-theta150-DF-seed5";
    const dfdrl::rl::AgentProperties written =
        dfdrl::rl::AgentProperties::readFile(sub / "constant/agentProperties");
    EXPECT_TRUE(written.sac.autoAlpha);
    EXPECT_DOUBLE_EQ(written.sac.alpha, 0.05);
    EXPECT_EQ(written.sac.batchSize, 4); // the case's other keys are kept
    EXPECT_EQ(written.lifter.history, 3);
    EXPECT_EQ(summaryRows(dir), 1u);

    // The overlay is part of the settings an entry is checked against.
    substituteInFile(dir / "system/probeSweepDict", "alpha: 0.05", "alpha: 0.1");
    r = probeSweep(dir, "-collect");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("sac.alpha: 0.05 against 0.1"), std::string::npos) << r.output;

    // A typo in it, and a key the sweep sets per entry, are refused with the line of agent:.
    fs::path bad = sweepCase(
        "agentTypo", "layouts:\n  - {layout: L_III, theta: [150]}\nagent:\n  sac: {autoAlfa: true}\n");
    r = probeSweep(bad, "-list");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("probeSweepDict:3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("autoAlfa"), std::string::npos) << r.output;
    fs::remove_all(bad);
    bad = sweepCase("agentEpisodes",
                    "layouts:\n  - {layout: L_III, theta: [150]}\nagent:\n  training: {episodes: 5}\n");
    r = probeSweep(bad, "-list");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("probeSweepDict:3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("training.episodes is set per entry by the sweep: use its episodes"),
              std::string::npos)
        << r.output;
    fs::remove_all(bad);
    fs::remove_all(dir);
}
