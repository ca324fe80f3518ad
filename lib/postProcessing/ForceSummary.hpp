#pragma once
// Summary of a force-coefficient history over a time window [from, to]:
//     ⟨C_D⟩, σ(C_D), max C_D, ⟨C_L⟩, σ(C_L), C_L,rms = sqrt(⟨C_L²⟩), max C_L   (population moments),
//     St = f · lRef / U∞ with f from the Welch PSD peak of C_L (Spectrum.hpp) and, independently,
//     from the up-crossings of ⟨C_L⟩ (ForceStatistics.hpp),
//     drag reduction against a baseline:  DR = 100 · (1 − ⟨C_D⟩ / ⟨C_D⟩_baseline)  [%]
// (the paper's measure of control performance; positive = less drag), and, given the action
// periods, what the actuators did (ActuationStatistics.hpp).
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "postProcessing/ActuationStatistics.hpp"
#include "postProcessing/ForceHistory.hpp"
#include "postProcessing/Spectrum.hpp"

namespace dfdrl {

struct ForceSummarySettings {
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();
    double lRef = 0.1; // reference length (the cylinder diameter)
    double UInf = 1.0; // reference speed
    WelchSettings welch;
    std::optional<ActionSampling> actions; // the action periods, for the actuators' statistics
};

struct ForceSummary {
    double from = 0, to = 0; // the first and last sample used
    std::size_t nSamples = 0;
    double meanCd = 0, stdCd = 0, maxCd = 0;
    double meanCl = 0, stdCl = 0, rmsCl = 0, maxCl = 0;
    double frequencyPsd = 0, strouhalPsd = 0;             // C_L's PSD peak
    double segmentDuration = 0;                           // of the Welch segments used for it
    double frequencyCrossings = 0, strouhalCrossings = 0; // 0 if fewer than two periods
    int periods = 0;                                      // whole lift periods between the up-crossings
    bool shedding = false;                                // the lift fluctuates (ForceStatistics.hpp)
    std::optional<double> baselineMeanCd, dragReduction;  // [%]
    std::vector<ActuationStatistics> actuation;           // with settings.actions: one per actuator column

    /// Why strouhalPsd means nothing, or "" if it is sound: no shedding (a steady lift), or a
    /// Welch segment holding fewer than minPsdPeriods periods of the peak, whose peak then sits in
    /// the lowest bins (a window of a period or two shows its own length, not the shedding).
    std::string strouhalPsdCaveat() const;
    static constexpr double minPsdPeriods = 4.0;

    /// name/value pairs in a fixed order, for the table and summary.dat (absent values omitted); an
    /// actuator column X gives actions, meanX, meanAbsX, rmsX and meanAbsChangeX.
    std::vector<std::pair<std::string, double>> entries() const;
};

/// 100 · (1 − meanCd / baselineMeanCd).
double dragReduction(double meanCd, double baselineMeanCd);

/// The summary of columns Cd and Cl of `history` (errors name the file if either is missing).
ForceSummary forceSummary(const ForceHistory& history, const ForceSummarySettings& settings,
                          std::optional<double> baselineMeanCd = std::nullopt);

/// summary.dat: a commented header (sources, lRef, magUInf, baseline, the PSD caveat as a
/// "# warning" line) and a "key value" line per entry, written atomically.  `baselineSource`
/// empty: no baseline line.
void writeForceSummary(const std::filesystem::path& file, const ForceSummary& summary,
                       const std::string& sources, const ForceSummarySettings& settings,
                       const std::string& baselineSource = "");

/// The "key value" lines of a summary.dat (or forceSummary.dat) that writeForceSummary wrote, by key.
/// IOError naming the file if it cannot be read, InputError naming file:line for a value that is no number.
std::map<std::string, double> readForceSummaryEntries(const std::filesystem::path& file);

/// ⟨C_D⟩ of a baseline history over [from, to] clipped to the history's own range.
double meanDrag(const ForceHistory& history, double from, double to);

} // namespace dfdrl
