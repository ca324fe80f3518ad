// cases/cylinder2D-meshStudy/Allrun as a user runs it (on a copy, with a run far shorter than the study's):
// it makes one run folder per grid from the tutorial with the grid's preset, time step and scheme,
// continues a stopped run from its latest time, and writes one summary row per grid.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <vector>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

fs::path copyOfMeshStudy() {
    const fs::path root = fs::temp_directory_path() / ("dfdrl_meshStudy_" + std::to_string(::getpid()));
    fs::remove_all(root);
    const fs::path caseDir = root / "cases/cylinder2D-meshStudy";
    fs::create_directories(caseDir.parent_path());
    fs::copy(fs::path(DFDRL_SOURCE_DIR) / "cases/cylinder2D-meshStudy", caseDir, fs::copy_options::recursive);
    fs::remove_all(caseDir / "results"); // the committed summaries are not the test's
    fs::create_directory_symlink(fs::path(DFDRL_SOURCE_DIR) / "tutorials", root / "tutorials");
    return caseDir;
}

std::vector<std::vector<std::string>> rows(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#')
            continue;
        std::vector<std::string> fields;
        std::istringstream cells(line);
        for (std::string f; std::getline(cells, f, '\t');)
            fields.push_back(f);
        out.push_back(fields);
    }
    return out;
}

} // namespace

TEST(MeshStudyCase, AllrunRunsEachGridAndContinuesAStoppedRun) {
    const fs::path caseDir = copyOfMeshStudy();
    const std::string allrun = "DFDRL_BIN=" + binDir.string() + " " + (caseDir / "Allrun").string();
    // gridI stopped at t = 0.05 (as at the end of a session), then the study to t = 0.1.
    RunResult r = run(allrun + " -grids 'coarse gridI' -endTime 0.05 -window 0.025");
    ASSERT_EQ(r.status, 0) << r.output;
    r = run(allrun + " -grids 'coarse gridI' -endTime 0.1 -window 0.05");
    ASSERT_EQ(r.status, 0) << r.output;

    const fs::path gridI = caseDir / "run.Re1000.gridI";
    EXPECT_NE(readFile(gridI / "system/cylinderMeshDict").find("preset: gridI "), std::string::npos);
    EXPECT_NE(readFile(gridI / "system/fvSchemes").find("div(phi,U): limitedLinearV 1 "), std::string::npos);
    const std::string controlDict = readFile(gridI / "system/controlDict");
    EXPECT_NE(controlDict.find("deltaT: 5e-4 "), std::string::npos) << controlDict;
    EXPECT_NE(controlDict.find("endTime: 0.1 "), std::string::npos) << controlDict;
    EXPECT_TRUE(fs::exists(gridI / "postProcessing/forceCoeffs/0.05/coefficient.dat")); // the continued part
    EXPECT_NE(readFile(gridI / "log.forceSummary").find("window      [0.05, 0.1]"), std::string::npos)
        << readFile(gridI / "log.forceSummary");

    const auto table = rows(readFile(caseDir / "results/Re1000.dat"));
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(table[0][0], "coarse");
    EXPECT_EQ(table[1][0], "gridI");
    EXPECT_EQ(table[1][1], "13573");
    EXPECT_EQ(table[1][3], "limitedLinearV 1");
    ASSERT_EQ(table[1].size(), 10u);
    EXPECT_GT(std::stod(table[1][4]), 0.1); // a mean drag from the run's forces
}
