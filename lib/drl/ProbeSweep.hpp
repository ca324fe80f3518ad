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
//   (a layouts item may carry its own states and repeats, e.g. {layout: L_I, repeats: 2})
//   parallel: 2                    # trainings at once (one per core)
//   environments: 1                # environments per training (threads each)
//   episodes: 200                  # optional: overrides agentProperties training.episodes
//   evaluationActions: 100         # dfEval -actions (default: the episode length)
//   agent:                         # optional: agentProperties keys laid over the case's for every entry
//     sac: {autoAlpha: true}
//
// Every entry becomes a sub-case <case>/sweep/<name>/ that shares the parent's mesh, stored
// uncontrolled state and its force history (symbolic links, not copies) and has its own
// constant/sensorProperties and agentProperties.  Each is trained by dfTrain and evaluated by
// dfEval (their logs in the sub-case); an interrupted one resumes from its checkpoint.  A finished
// entry packs its results into <case>/sweep/<name>/results/, small files that can be copied or
// committed on their own:
//
//   result.dat          the entry (name, layout, parameter, state, seed, episodes, evaluationActions),
//                       over the last 10 training episodes meanCd, return, stdCl; dfEval's dragReduction;
//                       the build that ran it (core/Version.hpp)
//   learningCurve.dat, evaluation.dat, diagnostics.dat, policy      from training/
//   forceSummary.dat, psd.dat, log.dfEval                           from dfEval's evaluation/
//   settings/           the constant/ and system/ dictionaries the entry ran with
//
// An entry with results/result.dat is finished and skipped.  sweep/summary.dat holds a row per
// finished entry (name, layout, parameter, state, seed, meanCd, return, stdCl, dragReduction, and
// dfEval's evaluationMeanCl, evaluationStdCl, actuationChange), read from the results folders only; an entry
// whose settings differ from what the sweep would give it now is refused (the file and key named), so one
// summary never mixes two setups.
//
// Entries can run anywhere (probeSweep -entry NAME on another machine or as a job-array task) and be
// collected: copy their results/ folders back to <case>/sweep/<name>/results/ and run -collect.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/Dictionary.hpp"

namespace dfdrl {

struct SweepEntry {
    std::string name;       // e.g. L_III-theta150-DF-seed0
    std::string layout;     // L_I, L_II, L_III, points, patchProbes
    std::string parameter;  // "theta 150", "N 4", or ""
    std::string sensorYaml; // constant/sensorProperties of the sub-case
    std::string state;      // dynamicFeature | vanilla
    long seed = 0;
};

struct SweepPlan {
    std::vector<SweepEntry> entries;
    int parallel = 1;
    int environments = 1;
    long episodes = 0;          // 0: agentProperties'
    long evaluationActions = 0; // 0: the episode length
    std::string agentOverlay;   // probeSweepDict's agent: (YAML), laid over agentProperties; "" without one

    /// Reads system/probeSweepDict of `caseDir` (and the base seed from its agentProperties);
    /// every layout is checked as sensorProperties would be, errors naming the sweep file's line.
    static SweepPlan read(const std::filesystem::path& caseDir);
};

struct SweepResult {
    double meanCd = 0, meanReturn = 0, stdCl = 0; // over the last 10 training episodes
    double dragReduction = 0;                     // dfEval's [%]
    std::string build; // buildVersion() of the probeSweep that packed it ("" before)
};

/// Where an entry stands in `caseDir`: finished (results/result.dat), started (its sub-case exists), or not.
enum class EntryStatus { toRun, started, finished };
EntryStatus entryStatus(const std::filesystem::path& caseDir, const SweepEntry& entry);
const char* toString(EntryStatus status);

/// The entry called `name`; InputError listing the plan's names if there is none.
const SweepEntry& findEntry(const SweepPlan& plan, const std::string& name);

/// Runs the given entries of the plan (indices; the unfinished ones, `plan.parallel` at a time) with the
/// dfTrain/dfEval binaries in `binDir`, then writes sweep/summary.dat; returns the entries run now.
/// `updateThreads` is each dfTrain's -threads; without it, the cores shared among the trainings that run at
/// once (at least 1 each), or, for one training, its sac.threads.
int runProbeSweep(const std::filesystem::path& caseDir, const SweepPlan& plan,
                  const std::vector<std::size_t>& entries, const std::filesystem::path& binDir,
                  std::optional<int> updateThreads = std::nullopt);

/// Writes sweep/summary.dat from the finished entries' results folders (refusing, with an InputError naming
/// the entry, file and key, any whose settings differ from the plan's); returns the entries tabulated.
std::size_t writeSweepSummary(const std::filesystem::path& caseDir, const SweepPlan& plan);

/// The folders of sweep/ with results that are no entry of the plan (a changed dictionary, a stray copy).
std::vector<std::string> unplannedResults(const std::filesystem::path& caseDir, const SweepPlan& plan);

} // namespace dfdrl
