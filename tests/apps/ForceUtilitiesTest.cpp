// End-to-end runs of forceSpectrum and forceSummary on a synthetic case folder whose force
// history is known: C_L = sin(2π·3t), C_D = 3.2 + 0.01 sin(2π·6t), D = 0.1, U∞ = 1, so St = 0.3
// from C_L and 0.6 from C_D; and the errors for a case without a history.
#include <gtest/gtest.h>

#include "AppTestSupport.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

/// A case folder with system/ and postProcessing/forceCoeffs/0/coefficient.dat sampled every
/// 0.001 over [0, 10], in the forceCoeffs function object's format; with `jet`, a Qstar_jet1 column
/// that holds +0.2 over even actions of 0.1 (100 rows) and −0.2 over odd ones.
fs::path syntheticCase(const std::string& name, double meanCd, double clAmplitude, bool jet = false) {
    const fs::path dir = fs::temp_directory_path() / ("dfdrl_forceUtilities_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    const fs::path file = dir / "postProcessing/forceCoeffs/0/coefficient.dat";
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    out << std::setprecision(12);
    out << "# Force coefficients\n# patches : (cylinder jet1 jet2)\n# magUInf : 1\n# lRef    : 0.1\n"
           "# Aref    : 0.001\n# rho     : 1\n# \n# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v"
        << (jet ? "\tQstar_jet1\n" : "\n");
    const double twoPi = 2.0 * std::numbers::pi;
    for (int i = 0; i <= 10000; ++i) {
        const double t = 0.001 * i;
        const double Cd = meanCd + 0.01 * std::sin(2 * twoPi * 3 * t);
        const double Cl = clAmplitude * std::sin(twoPi * 3 * t);
        out << t << '\t' << Cd << '\t' << Cl << '\t' << 0.9 * Cd << '\t' << 0.1 * Cd << '\t' << Cl << "\t0";
        if (jet)
            out << '\t' << ((i / 100) % 2 == 0 ? 0.2 : -0.2);
        out << '\n';
    }
    return dir;
}

double numberAfter(const std::string& text, const std::string& pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern + R"(\s*([-+0-9.eE]+))")))
        return std::nan("");
    return std::stod(m[1]);
}

std::map<std::string, double> readSummary(const fs::path& file) {
    std::map<std::string, double> values;
    std::istringstream in(readFile(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        std::string key;
        double value = 0;
        row >> key >> value;
        values[key] = value;
    }
    return values;
}

} // namespace

TEST(ForceUtilities, SpectrumFindsTheSheddingStrouhalNumber) {
    const fs::path dir = syntheticCase("spectrum", 3.2, 1.0);
    const RunResult r =
        run((binDir / "forceSpectrum").string() + " -case " + dir.string() + " -from 2 -segment 2");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NEAR(numberAfter(r.output, R"(Cl peak: f = [-+0-9.eE]+\s+St =)"), 0.3, 0.002) << r.output;
    EXPECT_NEAR(numberAfter(r.output, R"(Cd peak: f = [-+0-9.eE]+\s+St =)"), 0.6, 0.004) << r.output;

    const std::string psd = readFile(dir / "postProcessing/forceCoeffs/spectrum/psd.dat");
    EXPECT_NE(psd.find("# f\tSt\tPSD_Cd\tPSD_Cl\n"), std::string::npos);
    EXPECT_NE(psd.find("# window  : Hann (periodic), segment 2000 samples"), std::string::npos) << psd;
    EXPECT_NE(psd.find("overlap 0.5"), std::string::npos);
    // The largest PSD_Cl row is the bin at 3 Hz (df = 0.5), and its St column is f · 0.1.
    std::istringstream in(psd);
    std::string line;
    double bestF = -1, bestSt = -1, bestPsd = -1, integral = 0, df = 0, previousF = 0;
    int nRows = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        double f = 0, St = 0, psdCd = 0, psdCl = 0;
        row >> f >> St >> psdCd >> psdCl;
        if (nRows == 1)
            df = f - previousF;
        previousF = f;
        ++nRows;
        integral += psdCl;
        if (psdCl > bestPsd) {
            bestPsd = psdCl;
            bestF = f;
            bestSt = St;
        }
    }
    EXPECT_EQ(nRows, 1001); // N/2 + 1 bins of a 2000-sample segment
    EXPECT_NEAR(bestF, 3.0, 1e-9);
    EXPECT_NEAR(bestSt, 0.3, 1e-9);
    EXPECT_NEAR(df, 0.5, 1e-9);
    EXPECT_NEAR(integral * df, 0.5, 0.01); // variance of sin: A²/2
}

TEST(ForceUtilities, SummaryReportsMomentsStrouhalAndDragReduction) {
    const fs::path dir = syntheticCase("summary", 3.2, 1.0);
    // In an evaluation case, summary.dat is dfEval's: forceSummary writes beside it.
    const std::string evaluation = "# Force summary\n# key\tvalue\ndragReduction\t7.5\n";
    std::ofstream(dir / "postProcessing/forceCoeffs/summary.dat") << evaluation;
    RunResult r = run((binDir / "forceSummary").string() + " -case " + dir.string() + " -from 2 -baseline 4");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("drag reduction"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(dir / "postProcessing/forceCoeffs/summary.dat"), evaluation);
    std::map<std::string, double> s = readSummary(dir / "postProcessing/forceCoeffs/forceSummary.dat");
    EXPECT_NEAR(s["meanCd"], 3.2, 1e-5);
    EXPECT_NEAR(s["stdCd"], 0.01 / std::sqrt(2.0), 1e-5);
    EXPECT_NEAR(s["maxCd"], 3.21, 1e-5);
    EXPECT_NEAR(s["meanCl"], 0.0, 1e-4);
    EXPECT_NEAR(s["rmsCl"], 1 / std::sqrt(2.0), 1e-4);
    EXPECT_NEAR(s["maxCl"], 1.0, 1e-5);
    EXPECT_NEAR(s["StPsd"], 0.3, 0.003);
    EXPECT_NEAR(s["StCrossings"], 0.3, 1e-4);
    EXPECT_EQ(s["samples"], 8001);
    EXPECT_NEAR(s["dragReduction"], 20.0, 1e-3); // 100 (1 − 3.2/4)

    // The baseline as another case folder (C_D = 4 on average).
    const fs::path baseline = syntheticCase("summaryBaseline", 4.0, 1.2);
    r = run((binDir / "forceSummary").string() + " -case " + dir.string() + " -from 2 -baseline " +
            baseline.string());
    ASSERT_EQ(r.status, 0) << r.output;
    s = readSummary(dir / "postProcessing/forceCoeffs/forceSummary.dat");
    EXPECT_NEAR(s["baselineMeanCd"], 4.0, 1e-5);
    EXPECT_NEAR(s["dragReduction"], 20.0, 1e-3);

    // ... or as a coefficient.dat.
    r = run((binDir / "forceSummary").string() + " -case " + dir.string() + " -baseline " +
            (baseline / "postProcessing/forceCoeffs/0/coefficient.dat").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NEAR(readSummary(dir / "postProcessing/forceCoeffs/forceSummary.dat")["dragReduction"], 20.0,
                1e-3);
}

TEST(ForceUtilities, SummaryOfTheActuatorsOncePerAction) {
    const fs::path dir = syntheticCase("actuation", 3.2, 1.0, true);
    const RunResult r =
        run((binDir / "forceSummary").string() + " -case " + dir.string() + " -from 2 -actionInterval 0.1");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Qstar_jet1"), std::string::npos) << r.output;
    // The ends of actions 20..100 in [2, 10] (from t = 0): 41 at +0.2, 40 at −0.2, every change 0.4.
    std::map<std::string, double> s = readSummary(dir / "postProcessing/forceCoeffs/forceSummary.dat");
    EXPECT_EQ(s["actions"], 81);
    EXPECT_NEAR(s["meanQstar_jet1"], 0.2 / 81, 1e-12);
    EXPECT_NEAR(s["meanAbsQstar_jet1"], 0.2, 1e-12);
    EXPECT_NEAR(s["meanAbsChangeQstar_jet1"], 0.4, 1e-12);
    // Without -actionInterval, no actuator entries.
    ASSERT_EQ(run((binDir / "forceSummary").string() + " -case " + dir.string()).status, 0);
    EXPECT_EQ(readSummary(dir / "postProcessing/forceCoeffs/forceSummary.dat").count("actions"), 0u);
}

TEST(ForceUtilities, MissingHistoryIsAnErrorNamingTheFile) {
    const fs::path dir = fs::temp_directory_path() / "dfdrl_forceUtilities_empty";
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    for (const std::string app : {"forceSpectrum", "forceSummary"}) {
        const RunResult r = run((binDir / app).string() + " -case " + dir.string());
        EXPECT_NE(r.status, 0) << app << ": " << r.output;
        EXPECT_NE(r.output.find((dir / "postProcessing/forceCoeffs/0/coefficient.dat").string()),
                  std::string::npos)
            << app << ": " << r.output;
    }
}

TEST(ForceUtilities, BadOptionsAreErrors) {
    const fs::path dir = syntheticCase("badOptions", 3.2, 1.0);
    RunResult r = run((binDir / "forceSpectrum").string() + " -case " + dir.string() + " -from 9 -segment 5");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("shorten the segment"), std::string::npos) << r.output;
    r = run((binDir / "forceSpectrum").string() + " -case " + dir.string() + " -overlap 1");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("overlap must be in [0, 1)"), std::string::npos) << r.output;
    r = run((binDir / "forceSummary").string() + " -case " + dir.string() + " -from abc");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("option -from: 'abc' is not a number"), std::string::npos) << r.output;
    r = run((binDir / "forceSummary").string() + " -case " + dir.string() + " -baseline /no/such/place");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("neither a file, a case folder nor a number"), std::string::npos) << r.output;
    const fs::path jet = syntheticCase("badActions", 3.2, 1.0, true);
    r = run((binDir / "forceSummary").string() + " -case " + jet.string() + " -actionStart 1");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("option -actionStart needs -actionInterval"), std::string::npos) << r.output;
    r = run((binDir / "forceSummary").string() + " -case " + jet.string() + " -actionInterval 0.0015");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("no row at t = 0.0015"), std::string::npos) << r.output;
    r = run((binDir / "forceSummary").string() + " -case " + (dir / "postProcessing").string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("no system/ folder"), std::string::npos) << r.output;
}
