#pragma once
// dfEval's case: a copy of a training case that runs a trained policy from the stored
// uncontrolled state, with the case's own function objects (forces with Q*, probes, sensors),
// so that its results are a normal case folder (ParaView, forceSummary, forceSpectrum):
//
//   <output>/system, constant     copied; controlDict starts at the stored time and ends after
//                                 `actions` action periods; controlProperties' controller is
//                                 {type: policy, file: <policy>}
//   <output>/<initialTime>/       the stored state
#include <filesystem>

#include "drl/FlowControlEnvironment.hpp"

namespace dfdrl {

struct EvaluationPlan {
    std::filesystem::path policy; // the policy file
    long actions = 0;             // action periods to run (0: the episode length)
    double writeInterval = 0.0;   // between written fields (0: only the end)
    std::filesystem::path output; // the evaluation case
};

struct EvaluationCase {
    std::filesystem::path dir;
    double startTime = 0.0, endTime = 0.0;
    std::filesystem::path plantReference; // the training case's earliest folder: its U defines the plant
};

/// Builds the evaluation case; errors name the training case's files. `plan.output` is replaced
/// only if an earlier dfEval made it (io/OutputFolder.hpp); an output that is, contains or lies
/// in what the case owns (its settings, mesh, time folders, training) is an InputError.
EvaluationCase prepareEvaluationCase(const std::filesystem::path& caseDir, const EvaluationPlan& plan);

} // namespace dfdrl
