#pragma once
// The paper's sensor studies (§4.2, Fig. 8–9) as one job: train and evaluate an agent for every
// sensor layout of a list, with repeats, and tabulate the results.
//
// system/probeSweepDict (YAML):
//
//   layouts:                       # constant/sensorProperties entries; one list value expands
//     - {layout: L_III, theta: [0, 15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180]}
//     - {layout: L_II, N: [4, 8, 12, 24, 36]}
//   states: [dynamicFeature]       # and/or vanilla: the agentProperties state.type
//   repeats: 3                     # seeds training.seed + 0 .. repeats − 1
//   parallel: 2                    # trainings at once (one per core)
//   environments: 1                # environments per training (threads each)
//   episodes: 200                  # optional: overrides agentProperties training.episodes
//   evaluationActions: 100         # dfEval -actions (default: the episode length)
//
// Every entry becomes a sub-case <case>/sweep/<name>/ that shares the parent's mesh, stored
// uncontrolled state and its force history (symbolic links, not copies) and has its own
// constant/sensorProperties and agentProperties.  Each is trained by dfTrain and evaluated by
// dfEval (their logs in the sub-case); a finished entry leaves `result.dat` and is skipped when
// the sweep runs again, an interrupted one resumes from its checkpoint.  sweep/summary.dat holds a
// row per finished entry: name, layout, parameter, state, seed, and over the last 10 training
// episodes the mean C_D, return and std C_L, then dfEval's drag reduction [%].
#include <filesystem>
#include <string>
#include <vector>

#include "io/Dictionary.hpp"

namespace dfdrl {

struct SweepEntry {
    std::string name;        // e.g. L_III-theta150-dynamicFeature-seed0
    std::string layout;      // L_I, L_II, L_III, points
    std::string parameter;   // "theta 150", "N 4", or ""
    std::string sensorYaml;  // constant/sensorProperties of the sub-case
    std::string state;       // dynamicFeature | vanilla
    long seed = 0;
};

struct SweepPlan {
    std::vector<SweepEntry> entries;
    int parallel = 1;
    int environments = 1;
    long episodes = 0;          // 0: agentProperties'
    long evaluationActions = 0; // 0: the episode length

    /// Reads system/probeSweepDict of `caseDir` (and the base seed from its agentProperties);
    /// every layout is checked as sensorProperties would be, errors naming the sweep file's line.
    static SweepPlan read(const std::filesystem::path& caseDir);
};

struct SweepResult {
    double meanCd = 0, meanReturn = 0, stdCl = 0; // over the last 10 training episodes
    double dragReduction = 0;                    // dfEval's [%]
};

/// Runs the sweep with the dfTrain/dfEval binaries in `binDir`; returns the entries run now.
int runProbeSweep(const std::filesystem::path& caseDir, const SweepPlan& plan, const std::filesystem::path& binDir);

} // namespace dfdrl
