// Schäfer–Turek 2D-2 (Re = 100) through the applications, as a user runs it.
//   fast:       the coarse preset to t = 5; loose bounds that catch a regression in minutes
//   validation: the default mesh (gridII) to t = 8; the ST96 intervals themselves
#include <gtest/gtest.h>

#include "AppTestSupport.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "postProcessing/ForceStatistics.hpp"

namespace fs = std::filesystem;
using namespace dfdrl;
using namespace dfdrl::test;

namespace {

/// Runs the tutorial with `preset` to `endTime` and returns the statistics over t >= from.
ForceStatistics runSchaeferTurek(const std::string& preset, double endTime, double from) {
    // per process: two checkouts (or worktrees) may run this test at once
    const fs::path dir =
        fs::temp_directory_path() / ("dfdrl_st96_" + preset + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(re100Tutorial, dir, fs::copy_options::recursive);
    EXPECT_EQ(std::system(((dir / "Allclean").string() + " > /dev/null 2>&1").c_str()),
              0); // run in place before?
    substituteInFile(dir / "system/cylinderMeshDict", "preset: gridII", "preset: " + preset);
    substituteInFile(dir / "system/controlDict", "endTime: 8", "endTime: " + std::to_string(endTime));
    substituteInFile(dir / "system/controlDict", "writeInterval: 1 ", "writeInterval: 100 ");
    const std::string quiet = " > " + (dir / "log").string() + " 2>&1";
    EXPECT_EQ(std::system(((binDir / "cylinderMesh").string() + " -case " + dir.string() + quiet).c_str()),
              0);
    EXPECT_EQ(std::system(((binDir / "cylinderFoamDRL").string() + " -case " + dir.string() + quiet).c_str()),
              0)
        << readFile(dir / "log");

    std::vector<double> t, cd, cl;
    std::istringstream in(readFile(dir / "postProcessing/forceCoeffs/0/coefficient.dat"));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        double v[3];
        std::istringstream row(line);
        row >> v[0] >> v[1] >> v[2];
        t.push_back(v[0]);
        cd.push_back(v[1]);
        cl.push_back(v[2]);
    }
    const ForceStatistics s = forceStatistics(t, cd, cl, from, 0.1, 1.0);
    std::printf("%s: Cd max %.4f mean %.4f, Cl max %.4f, St %.4f over %d periods\n", preset.c_str(), s.maxCd,
                s.meanCd, s.maxCl, s.strouhal, s.periods);
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir); // kept for a look when the run failed
    return s;
}

} // namespace

TEST(SchaeferTurek, CoarseMeshSheds) {
    const ForceStatistics s = runSchaeferTurek("coarse", 5.0, 3.0);
    EXPECT_GE(s.periods, 5);
    EXPECT_NEAR(s.strouhal, 0.300, 0.008);
    EXPECT_NEAR(s.maxCd, 3.23, 0.03);
    EXPECT_NEAR(s.maxCl, 1.0, 0.1);
}

TEST(ValidationSchaeferTurek, DefaultMeshWithinBenchmarkIntervals) {
    const ForceStatistics s = runSchaeferTurek("gridII", 8.0, 4.0);
    EXPECT_GE(s.periods, 10);
    EXPECT_GE(s.maxCd, 3.22);
    EXPECT_LE(s.maxCd, 3.24);
    EXPECT_GE(s.maxCl, 0.99);
    EXPECT_LE(s.maxCl, 1.01);
    EXPECT_GE(s.strouhal, 0.295);
    EXPECT_LE(s.strouhal, 0.305);
}
