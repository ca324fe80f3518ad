// dfEval: runs a trained policy deterministically from the stored uncontrolled state and
// reports what it did to the forces.
//
//   dfEval [-case DIR] [-policy FILE] [-actions N] [-writeInterval T] [-output DIR] [-from T]
//
// Builds the evaluation case (default DIR/evaluation: lib/drl/PolicyEvaluation.hpp), runs it
// like cylinderFoamDRL with the policy as controller (forces with Q*, probes, sensors, fields
// every writeInterval), then writes postProcessing/forceCoeffs/summary.dat and spectrum/psd.dat
// there and prints mean C_D, the drag reduction against the stored uncontrolled run, std C_L,
// C_L rms and St, next to the same figures of the uncontrolled flow, and what each actuator did
// (its mean and mean change between actions: postProcessing/ActuationStatistics.hpp).
#include "control/FlowControl.hpp"
#include "control/Reward.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "drl/PolicyEvaluation.hpp"
#include "postProcessing/ForceSpectra.hpp"
#include "postProcessing/ForceSummary.hpp"
#include "run/FlowCase.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    const std::vector<ApplicationOption> options = {
        {"policy", true, "policy file (default: DIR/training/policy)"},
        {"actions", true, "action periods to run (default: the episode length, actionsPerEpisode)"},
        {"writeInterval", true, "simulated time between written fields (default: only the end)"},
        {"output", true,
         "the evaluation case folder (default: DIR/evaluation; replaced if an earlier dfEval made "
         "it, never the case's own folders)"},
        {"from", true, "start of the summary window (default: the middle of the run)"},
        {"segment", true, "Welch segment of the PSD in time units (default: the whole summary window)"},
    };
    return runApplication(
        argc, argv, "dfEval", "Runs a trained policy on the cylinder and summarises the forces.", options,
        [](const ApplicationArgs& args) {
            EvaluationPlan plan;
            plan.policy = args.get("policy", (args.caseDir / "training/policy").string());
            if (args.has("actions"))
                plan.actions = static_cast<long>(args.positiveNumber("actions", 1.0));
            if (args.has("writeInterval"))
                plan.writeInterval = args.positiveNumber("writeInterval", 1.0);
            plan.output = args.get("output", (args.caseDir / "evaluation").string());
            const EvaluationCase evaluation = prepareEvaluationCase(args.caseDir, plan);
            log::info("evaluation case: {}", evaluation.dir.string());

            // The run, as cylinderFoamDRL does it.
            FlowCase flowCase(evaluation.dir,
                              {.requireOwnPlant = true, .plantReference = evaluation.plantReference});
            const std::unique_ptr<FlowControl> control = FlowControl::read(flowCase);
            for (const std::string& line : flowCase.describe())
                log::info("{}", line);
            for (const std::string& line : control->describe())
                log::info("{}", line);
            log::info("");
            flowCase.run([&] { control->beforeStep(); });
            if (!flowCase.forceSettings())
                throw InputError("system/controlDict has no forceCoeffs function: nothing to summarise");

            // The forces under control against the stored uncontrolled run.
            const auto& [function, forces] = *flowCase.forceSettings();
            const auto [env, actuation] = readEnvironmentProperties(args.caseDir);
            ForceSummarySettings window;
            window.lRef = forces.lRef;
            window.UInf = forces.magUInf;
            window.from = args.number("from", 0.5 * (evaluation.startTime + evaluation.endTime));
            window.to = evaluation.endTime;
            ForceSummarySettings before = window;
            // The actuators once per action, from the evaluation's start (the uncontrolled run has none).
            if (control)
                window.actions = ActionSampling{evaluation.startTime,
                                                control->stepsPerAction() * flowCase.time().deltaT()};
            before.from = evaluation.startTime - env.baselineWindow;
            before.to = evaluation.startTime;
            const ForceHistory stored = ForceHistory::readFunctionObject(args.caseDir, function);
            const ForceHistory controlled = ForceHistory::readFunctionObject(evaluation.dir, function);
            const ForceHistory windowed = controlled.window(window.from, window.to);
            // One Hann segment over each whole window by default: an evaluation spans a few shedding
            // periods, and the usual quarter-length segments would leave bins as wide as St itself.
            if (args.has("segment")) {
                window.welch.segmentTime = args.positiveNumber("segment", 1.0);
                before.welch = window.welch;
            } else {
                window.welch.segmentSamples = windowed.time().size();
                before.welch.segmentSamples = stored.window(before.from, before.to).time().size();
            }
            const ForceSummary uncontrolled = forceSummary(stored, before);
            // The drag reduction is against the reward's baseline (whole lift periods of the stored run).
            const double baseline = baselineDrag(stored, before.from, before.to);
            const ForceSummary s = forceSummary(controlled, window, baseline);

            const std::filesystem::path out = evaluation.dir / "postProcessing" / function;
            writeForceSummary(out / "summary.dat", s, controlled.describeSources(), window,
                              fmt::format("{}, whole lift periods of [{:g}, {:g}]", stored.describeSources(),
                                          before.from, before.to));
            writeForceSpectra(out / "spectrum/psd.dat", windowed, forceSpectra(windowed, window.welch),
                              window.welch, window.lRef, window.UInf);

            log::info("");
            log::info("{:<14} {:>14} {:>14}", "", "uncontrolled", "policy");
            log::info("{:<14} {:>14} {:>14}", "window",
                      fmt::format("[{:g}, {:g}]", uncontrolled.from, uncontrolled.to),
                      fmt::format("[{:g}, {:g}]", s.from, s.to));
            log::info("{:<14} {:>14.4f} {:>14.4f}", "mean Cd", uncontrolled.meanCd, s.meanCd);
            log::info("{:<14} {:>14.4f} {:>14}", "Cd baseline", baseline, "");
            log::info("{:<14} {:>14} {:>13.2f}%", "drag reduction", "", *s.dragReduction);
            log::info("{:<14} {:>14.4f} {:>14.4f}", "std Cd", uncontrolled.stdCd, s.stdCd);
            log::info("{:<14} {:>14.4f} {:>14.4f}", "mean Cl", uncontrolled.meanCl, s.meanCl);
            log::info("{:<14} {:>14.4f} {:>14.4f}", "std Cl", uncontrolled.stdCl, s.stdCl);
            log::info("{:<14} {:>14.4f} {:>14.4f}", "Cl rms", uncontrolled.rmsCl, s.rmsCl);
            // A St the window cannot resolve is not printed as a number (the warning says why).
            const auto strouhal = [](const ForceSummary& f) {
                return f.strouhalPsdCaveat().empty() ? fmt::format("{:.4f}", f.strouhalPsd)
                                                     : std::string("n/a");
            };
            log::info("{:<14} {:>14} {:>14}", "St (PSD)", strouhal(uncontrolled), strouhal(s));
            for (const ActuationStatistics& a : s.actuation)
                log::info("{} at the ends of {} actions: mean {:.4f}, mean |x| {:.4f}, mean |change| {:.4f}",
                          a.column, a.actions, a.mean, a.meanAbs, a.meanAbsChange);
            for (const auto& [name, f] : {std::pair{"uncontrolled", &uncontrolled}, std::pair{"policy", &s}})
                if (const std::string caveat = f->strouhalPsdCaveat(); !caveat.empty())
                    log::warning("{}: {}", name, caveat);
            log::info("");
            log::info("Wrote {} and {}", (out / "summary.dat").string(), (out / "spectrum/psd.dat").string());
            return 0;
        });
}
