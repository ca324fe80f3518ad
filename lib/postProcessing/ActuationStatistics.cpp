#include "postProcessing/ActuationStatistics.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "postProcessing/ForceCoeffs.hpp"

namespace dfdrl {

std::vector<std::string> actuatorColumns(const ForceHistory& history) {
    const std::vector<std::string>& forces = forceCoefficientColumns();
    std::vector<std::string> columns;
    for (const std::string& name : history.columnNames())
        if (std::find(forces.begin(), forces.end(), name) == forces.end())
            columns.push_back(name);
    return columns;
}

namespace {

/// The rows that end the action periods inside [from, to].
std::vector<std::size_t> actionEndRows(const ForceHistory& history, const ActionSampling& sampling,
                                       double from, double to) {
    if (!(sampling.interval > 0.0))
        throw InputError(
            fmt::format("actuation statistics of {}: the action interval must be positive, not {}",
                        history.describeSources(), sampling.interval));
    const std::vector<double>& t = history.time();
    const double tolerance = 1e-3 * sampling.interval;
    const long first =
        std::max(1L, std::lround(std::ceil((from - sampling.start) / sampling.interval - 1e-9)));
    const long last = std::lround(std::floor((to - sampling.start) / sampling.interval + 1e-9));
    std::vector<std::size_t> rows;
    for (long k = first; k <= last; ++k) {
        const double end = sampling.start + static_cast<double>(k) * sampling.interval;
        auto it = std::lower_bound(t.begin(), t.end(), end - tolerance);
        if (it == t.end() || std::abs(*it - end) > tolerance)
            throw InputError(
                fmt::format("actuation statistics of {}: no row at t = {:g}, the end of action {} "
                            "(every {:g} from {:g}): the history must hold every time step",
                            history.describeSources(), end, k, sampling.interval, sampling.start));
        rows.push_back(static_cast<std::size_t>(it - t.begin()));
    }
    if (rows.empty())
        throw InputError(
            fmt::format("actuation statistics of {}: no action period (every {:g} from {:g}) ends in "
                        "[{:g}, {:g}]",
                        history.describeSources(), sampling.interval, sampling.start, from, to));
    return rows;
}

} // namespace

std::vector<ActuationStatistics> actuationStatistics(const ForceHistory& history,
                                                     const ActionSampling& sampling, double from, double to) {
    const std::vector<std::string> columns = actuatorColumns(history);
    if (columns.empty())
        return {};
    const std::vector<std::size_t> rows = actionEndRows(history, sampling, from, to);
    const double n = static_cast<double>(rows.size());
    std::vector<ActuationStatistics> statistics;
    for (const std::string& name : columns) {
        const std::vector<double>& x = history.column(name);
        ActuationStatistics s{.column = name, .actions = rows.size()};
        double sumSquares = 0.0, sumChanges = 0.0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const double v = x[rows[i]];
            s.mean += v;
            s.meanAbs += std::abs(v);
            sumSquares += v * v;
            if (i > 0)
                sumChanges += std::abs(v - x[rows[i - 1]]);
        }
        s.mean /= n;
        s.meanAbs /= n;
        s.rms = std::sqrt(sumSquares / n);
        s.meanAbsChange = rows.size() > 1 ? sumChanges / (n - 1.0) : 0.0;
        statistics.push_back(s);
    }
    return statistics;
}

} // namespace dfdrl
