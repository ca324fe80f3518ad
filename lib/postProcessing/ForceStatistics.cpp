#include "postProcessing/ForceStatistics.hpp"

#include <algorithm>
#include <cmath>

namespace dfdrl {

std::vector<double> upwardCrossings(const std::vector<double>& t, const std::vector<double>& signal,
                                    double level, double fromTime) {
    std::vector<double> crossings;
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i - 1] < fromTime)
            continue;
        const double a = signal[i - 1] - level, b = signal[i] - level;
        if (a < 0 && b >= 0)
            crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
    }
    return crossings;
}

ForceStatistics forceStatistics(const std::vector<double>& t, const std::vector<double>& Cd,
                                const std::vector<double>& Cl, double fromTime, double lRef, double Uinf) {
    ForceStatistics s;
    std::size_t first = 0;
    while (first < t.size() && t[first] < fromTime)
        ++first;
    const std::size_t n = t.size() - first;
    if (n == 0)
        return s;
    s.maxCd = -1e300;
    s.maxCl = -1e300;
    for (std::size_t i = first; i < t.size(); ++i) {
        s.meanCd += Cd[i] / n;
        s.meanCl += Cl[i] / n;
        s.maxCd = std::max(s.maxCd, Cd[i]);
        s.maxCl = std::max(s.maxCl, Cl[i]);
        s.rmsCl += Cl[i] * Cl[i] / n;
    }
    for (std::size_t i = first; i < t.size(); ++i) {
        s.stdCd += (Cd[i] - s.meanCd) * (Cd[i] - s.meanCd) / n;
        s.stdCl += (Cl[i] - s.meanCl) * (Cl[i] - s.meanCl) / n;
    }
    s.stdCd = std::sqrt(s.stdCd);
    s.stdCl = std::sqrt(s.stdCl);
    s.rmsCl = std::sqrt(s.rmsCl);

    s.shedding = s.stdCl > sheddingThreshold * std::max(std::abs(s.meanCd), std::abs(s.meanCl));
    if (!s.shedding)
        return s;
    const std::vector<double> crossings = upwardCrossings(t, Cl, s.meanCl, t[first]);
    if (crossings.size() >= 3) {
        s.periods = static_cast<int>(crossings.size()) - 1;
        s.frequency = s.periods / (crossings.back() - crossings.front());
        s.strouhal = s.frequency * lRef / Uinf;
    }
    return s;
}

} // namespace dfdrl
