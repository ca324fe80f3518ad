// ForceSummary (lib/postProcessing/ForceSummary.hpp) on synthetic histories whose moments are
// known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "../ErrorMessage.hpp"
#include "core/Error.hpp"
#include "postProcessing/ForceStatistics.hpp"
#include "postProcessing/ForceSummary.hpp"

using namespace dfdrl;
namespace fs = std::filesystem;

namespace {

/// t_i = i dt; Cd alternates 3 ± 0.5 (mean 3, std 0.5, max 3.5); Cl = 2 sin(2π f t), 40 samples a
/// period over whole periods (mean 0, std = rms = √2, max 2).
fs::path syntheticHistory(const std::string& name, int periods, double f, double dt) {
    const fs::path file = fs::temp_directory_path() / ("dfdrl_forceSummary_" + name) / "coefficient.dat";
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    out << "# Force coefficients\n# lRef    : 0.1\n# \n# Time\tCd\tCl\n";
    const int n = static_cast<int>(std::lround(periods / (f * dt)));
    for (int i = 0; i < n; ++i) {
        const double t = i * dt;
        out << fmt::format("{:.17g}\t{:.17g}\t{:.17g}\n", t, 3.0 + (i % 2 == 0 ? 0.5 : -0.5),
                           2.0 * std::sin(2.0 * std::numbers::pi * f * t));
    }
    return file;
}

} // namespace

TEST(ForceSummary, MomentsAndDragReductionAreExact) {
    const double f = 2.5, dt = 0.01; // 40 samples a period
    const ForceHistory h = ForceHistory::readFile(syntheticHistory("exact", 20, f, dt));
    ASSERT_EQ(h.size(), 800u);
    ForceSummarySettings settings;
    settings.lRef = 0.1;
    settings.UInf = 1.0;
    const ForceSummary s = forceSummary(h, settings, 4.0);
    EXPECT_EQ(s.nSamples, 800u);
    EXPECT_NEAR(s.meanCd, 3.0, 1e-13);
    EXPECT_NEAR(s.stdCd, 0.5, 1e-13);
    EXPECT_DOUBLE_EQ(s.maxCd, 3.5);
    EXPECT_NEAR(s.meanCl, 0.0, 1e-13);
    EXPECT_NEAR(s.rmsCl, std::sqrt(2.0), 1e-13);
    EXPECT_NEAR(s.stdCl, std::sqrt(2.0), 1e-13);
    EXPECT_NEAR(s.maxCl, 2.0, 1e-13);
    ASSERT_TRUE(s.dragReduction);
    EXPECT_NEAR(*s.dragReduction, 25.0, 1e-12); // 100 (1 − 3/4)
    EXPECT_EQ(*s.baselineMeanCd, 4.0);
    // Both estimates of the shedding frequency: St = 2.5 · 0.1 / 1.
    EXPECT_NEAR(s.strouhalCrossings, 0.25, 1e-6);
    EXPECT_NEAR(s.strouhalPsd, 0.25, 0.002);
    EXPECT_GT(s.periods, 15);
}

TEST(ForceSummary, WindowSelectsSamplesAndBaselineFromAHistory) {
    const double f = 2.5, dt = 0.01;
    const ForceHistory h = ForceHistory::readFile(syntheticHistory("window", 20, f, dt));
    ForceSummarySettings settings;
    settings.from = 1.0 - 1e-9;
    settings.to = 5.0 - 1e-9; // [1, 5): 400 samples, 10 whole periods
    const ForceSummary s = forceSummary(h, settings);
    EXPECT_EQ(s.nSamples, 400u);
    EXPECT_NEAR(s.from, 1.0, 1e-12);
    EXPECT_NEAR(s.to, 4.99, 1e-12);
    EXPECT_NEAR(s.meanCd, 3.0, 1e-13);
    EXPECT_NEAR(s.rmsCl, std::sqrt(2.0), 1e-12);
    EXPECT_FALSE(s.dragReduction);
    EXPECT_NEAR(meanDrag(h, 1.0 - 1e-9, 5.0 - 1e-9), 3.0, 1e-13);

    const auto entries = s.entries();
    EXPECT_EQ(entries.front().first, "from");
    EXPECT_EQ(entries.size(), 15u); // no baseline entries
}

TEST(ForceSummary, DragReductionFormulaAndErrors) {
    EXPECT_DOUBLE_EQ(dragReduction(2.4, 3.2), 25.0);
    EXPECT_DOUBLE_EQ(dragReduction(3.2, 3.2), 0.0);
    EXPECT_LT(dragReduction(3.5, 3.2), 0.0); // more drag: negative
    EXPECT_THROW(dragReduction(3.0, 0.0), InputError);

    const fs::path file = fs::temp_directory_path() / "dfdrl_forceSummary_noCl" / "coefficient.dat";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "# Time\tCd\n0\t3\n0.1\t3\n";
    const ForceHistory h = ForceHistory::readFile(file);
    try {
        forceSummary(h, ForceSummarySettings{});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("coefficient.dat:1: no column 'Cl'"), std::string::npos)
            << e.what();
    }
}

// A steady run (Re 20): the lift is constant up to round-off, whose crossings are no shedding
// periods and give no St; a sinusoidal lift of the same mean does shed.
TEST(ForceSummary, ConstantLiftIsNoShedding) {
    std::vector<double> t, cd, clSteady, clShedding;
    for (int i = 0; i <= 4000; ++i) {
        t.push_back(0.001 * i);
        cd.push_back(5.58);
        const double wobble = std::sin(2.0 * std::numbers::pi * 37.0 * t.back());
        clSteady.push_back(0.0106 + 1e-9 * wobble);
        clShedding.push_back(0.0106 + 0.5 * std::cos(2.0 * std::numbers::pi * 3.0 * t.back()));
    }
    const ForceStatistics steady = forceStatistics(t, cd, clSteady, 0.0, 0.1, 1.0);
    EXPECT_FALSE(steady.shedding);
    EXPECT_EQ(steady.periods, 0);
    EXPECT_EQ(steady.strouhal, 0.0);
    const ForceStatistics shedding = forceStatistics(t, cd, clShedding, 0.0, 0.1, 1.0);
    EXPECT_TRUE(shedding.shedding);
    EXPECT_EQ(shedding.periods, 11); // 12 up-crossings in 4 time units at f = 3
    EXPECT_NEAR(shedding.strouhal, 0.3, 1e-6);
}

// dfEval's and forceSummary's caveat on the PSD's St: none over many periods, one for a window
// of a period or so (the quick tutorial's 1.5 time units), and one without shedding.
TEST(ForceSummary, StrouhalCaveatForShortWindowsAndSteadyLift) {
    const double f = 2.5, dt = 0.01;
    const ForceHistory h = ForceHistory::readFile(syntheticHistory("caveat", 20, f, dt));
    ForceSummarySettings settings;
    settings.welch.segmentSamples = h.size();
    EXPECT_EQ(forceSummary(h, settings).strouhalPsdCaveat(), "");
    settings.to = 0.6; // 1.5 periods
    settings.welch.segmentSamples = 61;
    const ForceSummary shortWindow = forceSummary(h, settings);
    EXPECT_NE(shortWindow.strouhalPsdCaveat().find("holds only"), std::string::npos)
        << shortWindow.strouhalPsdCaveat();

    const fs::path file = fs::temp_directory_path() / "dfdrl_forceSummary_steady" / "coefficient.dat";
    fs::create_directories(file.parent_path());
    {
        std::ofstream out(file);
        out << "# Time\tCd\tCl\n";
        for (int i = 0; i < 40; ++i)
            out << 0.1 * i << "\t5.58\t0.0106\n";
    }
    ForceSummarySettings whole;
    whole.welch.segmentSamples = 40;
    const ForceSummary steady = forceSummary(ForceHistory::readFile(file), whole);
    EXPECT_NE(steady.strouhalPsdCaveat().find("no shedding"), std::string::npos)
        << steady.strouhalPsdCaveat();
    writeForceSummary(file.parent_path() / "summary.dat", steady, "test", ForceSummarySettings{});
    std::ifstream in(file.parent_path() / "summary.dat");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("# warning : StPsd: the lift does not fluctuate"), std::string::npos)
        << text.str();
}

TEST(ForceSummary, SummaryFileReadsBackWhatWasWritten) {
    const ForceHistory h = ForceHistory::readFile(syntheticHistory("readBack", 20, 2.5, 0.01));
    ForceSummarySettings settings;
    const ForceSummary s = forceSummary(h, settings, 4.0);
    const fs::path file = fs::temp_directory_path() / "dfdrl_forceSummary_readBack" / "summary.dat";
    writeForceSummary(file, s, "synthetic", settings, "given");
    const std::map<std::string, double> read = readForceSummaryEntries(file);
    ASSERT_EQ(read.size(), s.entries().size());
    for (const auto& [key, value] : s.entries())
        EXPECT_NEAR(read.at(key), value, 1e-9 * (1 + std::abs(value))) << key;
    // A line that is not "key value" is named with its line.
    std::ofstream(file, std::ios::app) << "stdCl\tabc\n";
    const std::string message = test::errorOf([&] { readForceSummaryEntries(file); });
    EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
    EXPECT_NE(message.find("expected 'key value'"), std::string::npos) << message;
    EXPECT_THROW(readForceSummaryEntries(file.parent_path() / "none.dat"), IOError);
}
