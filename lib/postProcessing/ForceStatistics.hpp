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
};

/// Times at which `signal` crosses `level` upwards, at or after `fromTime` (linear interpolation
/// between samples).
std::vector<double> upwardCrossings(const std::vector<double>& t, const std::vector<double>& signal, double level,
                                    double fromTime);

/// Statistics of samples with times t (ascending), over the samples with t >= fromTime.
ForceStatistics forceStatistics(const std::vector<double>& t, const std::vector<double>& Cd,
                                const std::vector<double>& Cl, double fromTime, double lRef, double Uinf);

} // namespace dfdrl
