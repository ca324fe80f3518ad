// forceSummary: means, fluctuations, extremes and Strouhal numbers of the force coefficients
// over a time window, and the drag reduction against a baseline (uncontrolled) run.
//
//   forceSummary -case DIR [-function forceCoeffs] [-from T] [-to T]
//                [-baseline FILE_OR_CASE_OR_NUMBER] [-baselineFrom T] [-baselineTo T]
//                [-lRef L] [-UInf U] [-segment T] [-overlap F] [-actionInterval T [-actionStart T]]
//
// Reads postProcessing/<function>/<startTime>/coefficient.dat of every start time (restarts
// merged), prints a table and writes postProcessing/<function>/forceSummary.dat (one "key value"
// line per quantity; not summary.dat, which is dfEval's in an evaluation case).  With
// -actionInterval, also what the actuators (the Qstar_/omega_ columns) did, sampled at the end of
// every action period (lib/postProcessing/ActuationStatistics.hpp).  The formulas:
// lib/postProcessing/ForceSummary.hpp and docs/post-processing.md.
#include <charconv>
#include <cmath>
#include <limits>

#include "core/Application.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/CaseDirectory.hpp"
#include "postProcessing/ForceHistory.hpp"
#include "postProcessing/ForceSummary.hpp"

using namespace dfdrl;

namespace {

/// ⟨C_D⟩ of the baseline: a number, a coefficient.dat, or a case folder whose function object of
/// the same name wrote the history.
double baselineMeanCd(const std::string& spec, const std::string& function, double from, double to,
                      std::string& description) {
    const std::filesystem::path path(spec);
    if (std::filesystem::is_directory(path)) {
        const ForceHistory h = ForceHistory::readFunctionObject(path, function);
        description = h.describeSources();
        return meanDrag(h, from, to);
    }
    if (std::filesystem::is_regular_file(path)) {
        description = spec;
        return meanDrag(ForceHistory::readFile(path), from, to);
    }
    if (const std::optional<double> value = parseNumber(spec)) {
        description = "given";
        return *value;
    }
    throw InputError(
        fmt::format("option -baseline: '{}' is neither a file, a case folder nor a number", spec));
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<ApplicationOption> options = {
        {"function", true, "name of the forceCoeffs function object (default: forceCoeffs)"},
        {"from", true, "first time of the window (default: the first sample)"},
        {"to", true, "last time of the window (default: the last sample)"},
        {"baseline", true,
         "baseline mean Cd for the drag reduction: a coefficient.dat, a case folder, or a number; "
         "a history is averaged over -baselineFrom..-baselineTo"},
        {"baselineFrom", true,
         "start of the baseline history's window (default: -from; give it when the baseline "
         "run does not cover -from, e.g. dfEval's case against its training case)"},
        {"baselineTo", true, "end of the baseline history's window (default: -to)"},
        {"lRef", true, "reference length for St (default: the file header's lRef, else 0.1)"},
        {"UInf", true, "reference speed for St (default: the file header's magUInf, else 1)"},
        {"segment", true, "Welch segment length for St from the PSD (default: a quarter of the window)"},
        {"overlap", true, "Welch segment overlap fraction (default: 0.5)"},
        {"actionInterval", true,
         "duration of one action (steps per action x deltaT): also the actuators' mean and "
         "mean change between actions"},
        {"actionStart", true, "time the first action period starts (default: the history's start time)"},
    };
    return runApplication(
        argc, argv, "forceSummary",
        "Mean, std, rms, maxima, Strouhal number and drag reduction of the force coefficients.", options,
        [](const ApplicationArgs& args) {
            const CaseDirectory cd(args.caseDir);
            const std::string function = args.get("function", "forceCoeffs");
            const ForceHistory history = ForceHistory::readFunctionObject(cd.root(), function);

            ForceSummarySettings settings;
            settings.from = args.number("from", settings.from);
            settings.to = args.number("to", settings.to);
            settings.lRef =
                args.positiveNumber("lRef", history.metadataNumber("lRef").value_or(settings.lRef));
            settings.UInf =
                args.positiveNumber("UInf", history.metadataNumber("magUInf").value_or(settings.UInf));
            settings.welch.segmentTime = args.number("segment", 0.0);
            if (args.has("segment") && !(settings.welch.segmentTime > 0.0))
                throw InputError(
                    fmt::format("option -segment: must be positive, not {}", settings.welch.segmentTime));
            settings.welch.overlap = args.number("overlap", settings.welch.overlap);

            if (args.has("actionInterval"))
                settings.actions = ActionSampling{args.number("actionStart", history.startTime()),
                                                  args.positiveNumber("actionInterval", 1.0)};
            else if (args.has("actionStart"))
                throw InputError("option -actionStart needs -actionInterval");

            std::optional<double> baseline;
            std::string baselineSource;
            if (args.has("baseline"))
                baseline =
                    baselineMeanCd(args.get("baseline"), function, args.number("baselineFrom", settings.from),
                                   args.number("baselineTo", settings.to), baselineSource);

            const ForceSummary s = forceSummary(history, settings, baseline);

            log::info("Force summary of {}", history.describeSources());
            log::info("  window      [{:.6g}, {:.6g}], {} samples", s.from, s.to, s.nSamples);
            log::info("  lRef = {}, UInf = {}", settings.lRef, settings.UInf);
            log::info("  {:<18} {:>14} {:>14} {:>14} {:>14}", "", "mean", "std", "rms", "max");
            log::info("  {:<18} {:>14.6g} {:>14.6g} {:>14} {:>14.6g}", "Cd", s.meanCd, s.stdCd, "", s.maxCd);
            log::info("  {:<18} {:>14.6g} {:>14.6g} {:>14.6g} {:>14.6g}", "Cl", s.meanCl, s.stdCl, s.rmsCl,
                      s.maxCl);
            log::info("  St (PSD peak)      {:.6g}  (f = {:.6g})", s.strouhalPsd, s.frequencyPsd);
            if (const std::string caveat = s.strouhalPsdCaveat(); !caveat.empty())
                log::warning("{}", caveat);
            if (s.periods > 0)
                log::info("  St (up-crossings)  {:.6g}  (f = {:.6g}, {} periods)", s.strouhalCrossings,
                          s.frequencyCrossings, s.periods);
            else
                log::info("  St (up-crossings)  n/a (fewer than two lift periods)");
            for (const ActuationStatistics& a : s.actuation)
                log::info(
                    "  {:<18} mean {:.6g}, mean |x| {:.6g}, rms {:.6g}, mean |change| {:.6g} ({} actions)",
                    a.column, a.mean, a.meanAbs, a.rms, a.meanAbsChange, a.actions);
            if (s.dragReduction)
                log::info("  drag reduction     {:.4g} %  (baseline <Cd> = {:.6g}, {})", *s.dragReduction,
                          *s.baselineMeanCd, baselineSource);

            const std::filesystem::path file = cd.root() / "postProcessing" / function / "forceSummary.dat";
            writeForceSummary(file, s, history.describeSources(), settings, baseline ? baselineSource : "");
            log::info("Wrote {}", file.string());
            return 0;
        });
}
