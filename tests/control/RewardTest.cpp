// The reward (paper eq. 2.4) on synthetic force histories, and the drag baseline measured from
// a stored force file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <utility>

#include "control/Reward.hpp"

using namespace dfdrl;
namespace fs = std::filesystem;

TEST(Reward, IsBaselineMinusMeanDragMinusWeightedMeanLift) {
    const std::vector<double> cd{3.0, 3.1, 3.2, 3.1};    // mean 3.1
    const std::vector<double> cl{-0.5, 0.1, -0.3, -0.1}; // mean −0.2
    RewardSettings s{3.2, 0.1};
    EXPECT_NEAR(dragReward(s, cd, cl), 3.2 - 3.1 - 0.1 * 0.2, 1e-14);
    s.liftWeight = 0.0; // the "cheating" reward without lift penalty
    EXPECT_NEAR(dragReward(s, cd, cl), 0.1, 1e-14);
    EXPECT_THROW(dragReward(s, std::vector<double>{}, std::vector<double>{}), Error);
    EXPECT_THROW(dragReward(s, cd, std::vector<double>{1.0}), Error);
}

namespace {
/// A force file like forceCoeffs writes, with Cd = 3.2 + 0.05 sin(2·2πft) and Cl = sin(2πft).
/// C_D, C_L at t = 0, 5e-4, …, t1 from `forces(t)`.
template <typename Forces> ForceHistory forceHistoryOf(double t1, Forces forces) {
    // One file per process: ctest runs the tests of this file side by side.
    const fs::path file =
        fs::temp_directory_path() / ("dfdrl_reward_coefficient_" + std::to_string(getpid()) + ".dat");
    std::ofstream out(file);
    out << "# Force coefficients\n# Time\tCd\tCl\n";
    const double dt = 5e-4;
    for (long i = 0; i * dt <= t1 + 1e-12; ++i) {
        const double t = i * dt;
        const auto [cd, cl] = forces(t);
        out << t << '\t' << cd << '\t' << cl << '\n';
    }
    out.close();
    ForceHistory history = ForceHistory::readFile(file);
    fs::remove(file);
    return history;
}

ForceHistory syntheticForceHistory(double f, double t1) {
    return forceHistoryOf(t1, [f](double t) {
        const double w = 2 * std::numbers::pi * f * t;
        return std::pair{3.2 + 0.05 * std::sin(2 * w + 0.3), std::sin(w)};
    });
}
} // namespace

TEST(Reward, BaselineIsTheMeanDragOverWholeLiftPeriods) {
    const ForceHistory h = syntheticForceHistory(3.0, 10.0);
    // [2.1, 9.05] holds 20.85 periods; a plain mean would be biased by the partial one.
    EXPECT_NEAR(baselineDrag(h, 2.1, 9.05), 3.2, 2e-6);
}

TEST(Reward, BaselineOfASteadyFlowIsItsDrag) {
    // A constant lift (a steady wake, e.g. below the onset of shedding): no periods to average over.
    const ForceHistory h = forceHistoryOf(4.0, [](double) { return std::pair{5.5, 0.0106}; });
    EXPECT_NEAR(baselineDrag(h, 2.0, 4.0), 5.5, 1e-12);
}

TEST(Reward, BaselineOfAFlowThatIsNeitherPeriodicNorSteadyIsRefused) {
    // A start-up: the lift still constant, the drag still falling.
    const ForceHistory h = forceHistoryOf(4.0, [](double t) { return std::pair{5.0 - 0.1 * t, 0.0}; });
    try {
        baselineDrag(h, 1.0, 2.0);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("neither periodic nor steady in [1, 2]"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("from 4.9 to 4.8"), std::string::npos) << e.what();
    }
}

TEST(Reward, BaselineNeedsTwoPeriods) {
    const ForceHistory h = syntheticForceHistory(3.0, 10.0);
    try {
        baselineDrag(h, 1.0, 1.5);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dfdrl_reward_coefficient_"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("at least two"), std::string::npos) << e.what();
    }
}
