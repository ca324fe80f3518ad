#include "control/Reward.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Error.hpp"
#include "postProcessing/ForceStatistics.hpp"

namespace dfdrl {

double dragReward(const RewardSettings& settings, std::span<const double> cd, std::span<const double> cl) {
    if (cd.empty() || cd.size() != cl.size())
        throw Error("dragReward: the action period has no samples, or C_D and C_L differ in length");
    const double n = static_cast<double>(cd.size());
    const double meanCd = std::accumulate(cd.begin(), cd.end(), 0.0) / n;
    const double meanCl = std::accumulate(cl.begin(), cl.end(), 0.0) / n;
    return settings.baselineCd - meanCd - settings.liftWeight * std::abs(meanCl);
}

double baselineDrag(const ForceHistory& history, double from, double to) {
    const ForceHistory w = history.window(from, to);
    const std::vector<double>& t = w.time();
    const std::vector<double>& cd = w.column("Cd");
    const std::vector<double>& cl = w.column("Cl");
    const double n = static_cast<double>(cl.size());
    const double meanCl = std::accumulate(cl.begin(), cl.end(), 0.0) / n;
    const double meanCd = std::accumulate(cd.begin(), cd.end(), 0.0) / n;
    double varianceCl = 0.0;
    for (const double c : cl)
        varianceCl += (c - meanCl) * (c - meanCl) / n;
    if (std::sqrt(varianceCl) <= sheddingThreshold * std::max(std::abs(meanCd), std::abs(meanCl))) {
        // No shedding: a steady flow's baseline is its drag, a flow still on its way there has none.
        const double drift = std::abs(cd.back() - cd.front());
        if (drift > sheddingThreshold * std::abs(meanCd))
            throw InputError(
                fmt::format("{}: the uncontrolled run is neither periodic nor steady in [{:g}, {:g}]: its "
                            "lift is constant but its drag goes from {:.6g} to {:.6g} (run it longer)",
                            history.describeSources(), from, to, cd.front(), cd.back()));
        return meanCd;
    }
    const std::vector<double> crossings = upwardCrossings(t, cl, meanCl, t.front());
    if (crossings.size() < 3)
        throw InputError(
            fmt::format("{}: the uncontrolled run holds {} lift period(s) in [{:g}, {:g}]; the drag "
                        "baseline needs at least two (run it longer, or widen the window)",
                        history.describeSources(), crossings.empty() ? 0 : crossings.size() - 1, from, to));
    // Trapezoidal mean of C_D over [first crossing, last crossing].
    double integral = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double a = std::max(t[i - 1], crossings.front()), b = std::min(t[i], crossings.back());
        if (b <= a)
            continue;
        const auto at = [&](double x) {
            return cd[i - 1] + (cd[i] - cd[i - 1]) * (x - t[i - 1]) / (t[i] - t[i - 1]);
        };
        integral += 0.5 * (at(a) + at(b)) * (b - a);
    }
    return integral / (crossings.back() - crossings.front());
}

} // namespace dfdrl
