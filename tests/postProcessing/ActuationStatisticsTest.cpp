// ActuationStatistics (lib/postProcessing/ActuationStatistics.hpp) and the actuators' entries of
// ForceSummary, on synthetic force histories whose actions are known.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../ErrorMessage.hpp"
#include "postProcessing/ActuationStatistics.hpp"
#include "postProcessing/ForceSummary.hpp"

using namespace dfdrl;
using dfdrl::test::contains;
using dfdrl::test::errorOf;
namespace fs = std::filesystem;

namespace {

/// A history from t = 1 written every `every` steps of 0.01, actions of 5 steps: action k
/// (k = 1, 2, …) ends at 1 + 0.05 k with Qstar_jet1 = +0.5 for odd k and −0.5 for even k (in
/// between, the smoothing's values, arbitrary here), Qstar_jet2 = −Qstar_jet1, omega_cylinder 0.3.
fs::path actionHistory(const std::string& name, int every = 1, bool actuators = true) {
    const fs::path file = fs::temp_directory_path() / ("dfdrl_actuation_" + name) / "coefficient.dat";
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    out << "# Force coefficients\n# lRef    : 0.1\n# \n# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v";
    if (actuators)
        out << "\tQstar_jet1\tQstar_jet2\tomega_cylinder";
    out << "\n";
    for (int i = 0; i <= 100; i += every) {
        const double t = 1.0 + 0.01 * i;
        const int k = (i + 4) / 5; // the action that ends at or after step i
        const double q = i % 5 == 0 ? (k % 2 == 1 ? 0.5 : -0.5) : 0.1 * (i % 5);
        out << fmt::format("{:.17g}\t3\t0\t2.9\t0.1\t0\t0", t);
        if (actuators)
            out << fmt::format("\t{:.17g}\t{:.17g}\t0.3", q, -q);
        out << "\n";
    }
    return file;
}

} // namespace

TEST(ActuationStatistics, ActuatorColumnsAreThoseAfterTheForces) {
    const ForceHistory h = ForceHistory::readFile(actionHistory("columns"));
    EXPECT_EQ(actuatorColumns(h), (std::vector<std::string>{"Qstar_jet1", "Qstar_jet2", "omega_cylinder"}));
    const ForceHistory bare = ForceHistory::readFile(actionHistory("bare", 1, false));
    EXPECT_TRUE(actuatorColumns(bare).empty());
    EXPECT_TRUE(actuationStatistics(bare, {1.0, 0.05}, 1.0, 2.0).empty());
}

TEST(ActuationStatistics, SwitchingJetsAtEveryActionEnd) {
    const ForceHistory h = ForceHistory::readFile(actionHistory("switching"));
    // Actions 1..20 end in (1, 2]: ten at +0.5, ten at −0.5, every change 1.
    const std::vector<ActuationStatistics> s = actuationStatistics(h, {1.0, 0.05}, 1.0, 2.0);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].column, "Qstar_jet1");
    EXPECT_EQ(s[0].actions, 20u);
    EXPECT_NEAR(s[0].mean, 0.0, 1e-15);
    EXPECT_NEAR(s[0].meanAbs, 0.5, 1e-15);
    EXPECT_NEAR(s[0].rms, 0.5, 1e-15);
    EXPECT_NEAR(s[0].meanAbsChange, 1.0, 1e-15);
    EXPECT_NEAR(s[1].meanAbsChange, 1.0, 1e-15);
    // A constant actuator does not change.
    EXPECT_NEAR(s[2].mean, 0.3, 1e-15);
    EXPECT_NEAR(s[2].meanAbsChange, 0.0, 1e-15);
}

TEST(ActuationStatistics, OnlyTheActionsEndingInTheWindowCount) {
    const ForceHistory h = ForceHistory::readFile(actionHistory("window"));
    // [1.5, 1.62]: the ends of actions 10, 11, 12 (−0.5, +0.5, −0.5); the mid-action rows are not sampled.
    const ActuationStatistics s = actuationStatistics(h, {1.0, 0.05}, 1.5, 1.62).front();
    EXPECT_EQ(s.actions, 3u);
    EXPECT_NEAR(s.mean, -0.5 / 3.0, 1e-15);
    EXPECT_NEAR(s.meanAbsChange, 1.0, 1e-15);
    // One action: no change to average.
    const ActuationStatistics one = actuationStatistics(h, {1.0, 0.05}, 1.49, 1.53).front();
    EXPECT_EQ(one.actions, 1u);
    EXPECT_EQ(one.meanAbsChange, 0.0);
}

TEST(ActuationStatistics, ErrorsNameTheFileAndTheMissingRow) {
    const ForceHistory h = ForceHistory::readFile(actionHistory("errors"));
    EXPECT_TRUE(contains(errorOf([&] { actuationStatistics(h, {1.0, 0.0}, 1.0, 2.0); }), "must be positive"));
    EXPECT_TRUE(contains(errorOf([&] {
                             actuationStatistics(h, {1.0, 0.05}, 1.51, 1.54);
                         }),
                         "no action period"));
    // Written every third step: the end of action 1 (t = 1.05) has no row.
    const fs::path sparse = actionHistory("sparse", 3);
    const std::string message = errorOf([&] {
        actuationStatistics(ForceHistory::readFile(sparse), {1.0, 0.05}, 1.0, 2.0);
    });
    EXPECT_TRUE(contains(message, sparse.string()));
    EXPECT_TRUE(contains(message, "no row at t = 1.05"));
}

TEST(ActuationStatistics, ForceSummaryWritesTheActuatorsEntries) {
    const ForceHistory h = ForceHistory::readFile(actionHistory("summary"));
    ForceSummarySettings settings;
    settings.from = 1.0;
    settings.to = 2.0;
    EXPECT_TRUE(forceSummary(h, settings).actuation.empty()); // without the action periods: none
    settings.actions = ActionSampling{1.0, 0.05};
    const ForceSummary s = forceSummary(h, settings);
    std::map<std::string, double> entries;
    for (const auto& [key, value] : s.entries())
        entries[key] = value;
    EXPECT_EQ(entries.at("actions"), 20.0);
    EXPECT_NEAR(entries.at("meanAbsQstar_jet1"), 0.5, 1e-15);
    EXPECT_NEAR(entries.at("rmsQstar_jet2"), 0.5, 1e-15);
    EXPECT_NEAR(entries.at("meanAbsChangeQstar_jet1"), 1.0, 1e-15);
    EXPECT_NEAR(entries.at("meanomega_cylinder"), 0.3, 1e-15);
}
