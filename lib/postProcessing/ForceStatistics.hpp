#pragma once
// Statistics of force-coefficient histories: means, extremes, and the shedding frequency from
// the lift signal's upward zero crossings (interpolated linearly between samples).
#include <vector>

namespace dfdrl {

struct ForceStatistics {
    double meanCd = 0, maxCd = 0, stdCd = 0;
    double meanCl = 0, maxCl = 0, stdCl = 0, rmsCl = 0;
    double frequency = 0; // of the lift oscillation [1/time]; 0 if fewer than two periods
    double strouhal = 0;  // frequency · lRef / U∞
    int periods = 0;
    // Whether the lift fluctuates at all: σ(C_L) > sheddingThreshold · max(|⟨C_D⟩|, |⟨C_L⟩|). A
    // steady flow's lift only wobbles by round-off, whose crossings are no periods: without
    // shedding, periods, frequency and strouhal stay 0.
    bool shedding = false;
};

/// Relative size of σ(C_L) below which the lift counts as constant (no shedding).
inline constexpr double sheddingThreshold = 1e-3;

/// Times at which `signal` crosses `level` upwards, at or after `fromTime` (linear interpolation
/// between samples).
std::vector<double> upwardCrossings(const std::vector<double>& t, const std::vector<double>& signal,
                                    double level, double fromTime);

/// Statistics of samples with times t (ascending), over the samples with t >= fromTime.
ForceStatistics forceStatistics(const std::vector<double>& t, const std::vector<double>& Cd,
                                const std::vector<double>& Cl, double fromTime, double lRef, double Uinf);

} // namespace dfdrl
