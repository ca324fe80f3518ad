#include "postProcessing/ForceSummary.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Application.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "postProcessing/ForceStatistics.hpp"

namespace dfdrl {

double dragReduction(double meanCd, double baselineMeanCd) {
    if (!(baselineMeanCd != 0.0) || !std::isfinite(baselineMeanCd))
        throw InputError(fmt::format("the baseline mean drag coefficient must be finite and non-zero, not {}",
                                     baselineMeanCd));
    return 100.0 * (1.0 - meanCd / baselineMeanCd);
}

ForceSummary forceSummary(const ForceHistory& history, const ForceSummarySettings& settings,
                          std::optional<double> baselineMeanCd) {
    history.requireColumns({"Cd", "Cl"});
    const ForceHistory w = history.window(settings.from, settings.to);
    const std::vector<double>& t = w.time();
    const std::vector<double>& Cd = w.column("Cd");
    const std::vector<double>& Cl = w.column("Cl");

    ForceSummary s;
    s.from = t.front();
    s.to = t.back();
    s.nSamples = t.size();
    const ForceStatistics stats = forceStatistics(t, Cd, Cl, t.front(), settings.lRef, settings.UInf);
    s.meanCd = stats.meanCd;
    s.stdCd = stats.stdCd;
    s.maxCd = stats.maxCd;
    s.meanCl = stats.meanCl;
    s.stdCl = stats.stdCl;
    s.rmsCl = stats.rmsCl;
    s.maxCl = stats.maxCl;
    s.frequencyCrossings = stats.frequency;
    s.strouhalCrossings = stats.strouhal;
    s.periods = stats.periods;
    s.shedding = stats.shedding;

    if (t.size() >= 2) {
        // Welch needs uniform samples; an adaptive time step is interpolated onto its mean step.
        double dt = uniformInterval(t);
        const Eigen::VectorXd cl =
            dt > 0.0
                ? Eigen::Map<const Eigen::VectorXd>(Cl.data(), static_cast<Eigen::Index>(Cl.size())).eval()
                : resampleUniform(t, Cl, dt = (t.back() - t.front()) / (t.size() - 1));
        const Spectrum psd = welchSpectrum(cl, dt, settings.welch);
        s.frequencyPsd = psd.peakFrequency();
        s.segmentDuration = psd.segmentDuration();
        s.strouhalPsd = strouhalNumber(s.frequencyPsd, settings.lRef, settings.UInf);
    }
    if (baselineMeanCd) {
        s.baselineMeanCd = *baselineMeanCd;
        s.dragReduction = dragReduction(s.meanCd, *baselineMeanCd);
    }
    if (settings.actions)
        s.actuation = actuationStatistics(history, *settings.actions, s.from, s.to);
    return s;
}

double meanDrag(const ForceHistory& history, double from, double to) {
    const ForceHistory w = history.window(from, to);
    const std::vector<double>& Cd = w.column("Cd");
    double sum = 0.0;
    for (double c : Cd)
        sum += c;
    return sum / Cd.size();
}

std::string ForceSummary::strouhalPsdCaveat() const {
    if (!shedding)
        return fmt::format("the lift does not fluctuate (std Cl {:.2g}): no shedding, no St", stdCl);
    const double periodsInSegment = frequencyPsd * segmentDuration;
    if (periodsInSegment < minPsdPeriods)
        return fmt::format(
            "the PSD segment holds only {:.2g} periods of its peak, which sits in the lowest bins: "
            "St {:.4g} is unreliable (lengthen the segment or the window)",
            periodsInSegment, strouhalPsd);
    return "";
}

std::vector<std::pair<std::string, double>> ForceSummary::entries() const {
    std::vector<std::pair<std::string, double>> e = {
        {"from", from},
        {"to", to},
        {"samples", static_cast<double>(nSamples)},
        {"meanCd", meanCd},
        {"stdCd", stdCd},
        {"maxCd", maxCd},
        {"meanCl", meanCl},
        {"stdCl", stdCl},
        {"rmsCl", rmsCl},
        {"maxCl", maxCl},
        {"frequencyPsd", frequencyPsd},
        {"StPsd", strouhalPsd},
        {"frequencyCrossings", frequencyCrossings},
        {"StCrossings", strouhalCrossings},
        {"periods", static_cast<double>(periods)},
    };
    if (baselineMeanCd)
        e.emplace_back("baselineMeanCd", *baselineMeanCd);
    if (dragReduction)
        e.emplace_back("dragReduction", *dragReduction);
    if (!actuation.empty())
        e.emplace_back("actions", static_cast<double>(actuation.front().actions));
    for (const ActuationStatistics& a : actuation) {
        e.emplace_back("mean" + a.column, a.mean);
        e.emplace_back("meanAbs" + a.column, a.meanAbs);
        e.emplace_back("rms" + a.column, a.rms);
        e.emplace_back("meanAbsChange" + a.column, a.meanAbsChange);
    }
    return e;
}

std::map<std::string, double> readForceSummaryEntries(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in)
        throw IOError(fmt::format("cannot read {}", file.string()));
    std::map<std::string, double> entries;
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (line.empty() || line.front() == '#')
            continue;
        std::istringstream fields(line);
        std::string key, value;
        fields >> key >> value;
        const std::optional<double> number = parseNumber(value);
        if (key.empty() || !number)
            throw InputError(
                fmt::format("{}:{}: expected 'key value', not '{}'", file.string(), lineNumber, line));
        entries[key] = *number;
    }
    return entries;
}

void writeForceSummary(const std::filesystem::path& file, const ForceSummary& summary,
                       const std::string& sources, const ForceSummarySettings& settings,
                       const std::string& baselineSource) {
    std::string text = fmt::format("# Force summary\n# source  : {}\n# lRef    : {}\n# magUInf : {}\n",
                                   sources, settings.lRef, settings.UInf);
    if (!baselineSource.empty())
        text += fmt::format("# baseline: {}\n", baselineSource);
    if (const std::string caveat = summary.strouhalPsdCaveat(); !caveat.empty())
        text += fmt::format("# warning : StPsd: {}\n", caveat);
    text += "#\n# key\tvalue\n";
    for (const auto& [key, value] : summary.entries())
        text += fmt::format("{}\t{:.10g}\n", key, value);
    writeFileAtomically(file, text);
}

} // namespace dfdrl
