#pragma once
// What dfTrain does (paper Algorithm 1 on the cylinder): N FlowControlEnvironments of one case
// side by side, an agent (SAC or PPO, by `algorithm:`) and its state lifter from constant/agentProperties
// (rl/AgentProperties.hpp), trained for the planned number of episodes, with its outputs in
// <case>/training/:
//
//   learningCurve.dat   one row per episode: episode (from 1, as the log counts), environment,
//                       envSteps, return, Cd, Cl, stdCl, meanAbsCl, dragReduction [%], wallTime
//                       [s since the start]; a header line "# episodes : counted from 1" tells
//                       it from the files of earlier versions, which counted from 0
//   checkpoint          agent (networks, optimisers, replay buffer, random state, counters) and
//                       lifter statistics, written atomically every checkpointInterval episodes
//                       and at the end (rl/Checkpoint.hpp)
//   policy              the actor and the lifter: what dfEval and cylinderFoamDRL run
//   policy.best         the same, written at the evaluation with the highest return so far
//   diagnostics.dat     per episode that updated the agent: the means of the agent's diagnostics (for SAC
//                       critic and actor losses, mean Q, alpha, entropy, gradient norms; docs/rl.md)
//   evaluation.dat      every evaluationInterval episodes, evaluationEpisodes deterministic episodes
//                       on environment 0: episodes, envSteps, return, Cd, Cl, stdCl, meanAbsCl,
//                       dragReduction, wallTime
//
// Without resume, a training folder that holds a checkpoint is an error (it is never replaced);
// resume = true goes on from the checkpoint: the learning curve keeps its rows up to the
// checkpoint's episode count and the run continues exactly as if it had not stopped (with the
// same number of environments and the same algorithm).
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "drl/FlowControlEnvironment.hpp"
#include "rl/AgentProperties.hpp"
#include "rl/StateLifter.hpp"
#include "rl/Training.hpp"

namespace dfdrl {

/// The rows of a learningCurve.dat: each data line as written and its numbers (columns as above).
struct LearningCurve {
    std::vector<std::string> lines;
    std::vector<std::vector<double>> rows;
};
/// Reads `file` (an empty curve if it does not exist); a row of fewer than `columns` numbers (a killed run)
/// is left out.  Episodes count from 1: those of a file without the mark that says so (an earlier version's
/// learning curve, counted from 0) are renumbered (rows and lines).  Also reads the other tables of
/// training/.
LearningCurve readLearningCurve(const std::filesystem::path& file, std::size_t columns = 10);

/// Where a training's wall time went (this run, not before a resume).
struct TrainingThroughput {
    long envSteps = 0;               // actions, over all environments
    long updates = 0;                // the agent's gradient steps
    double environmentSeconds = 0.0; // stepping the flows (side by side)
    double agentSeconds = 0.0;       // acting, lifting, remembering, learning
};

/// The value of dfTrain's and probeSweep's -threads as sac.threads takes it, `auto` resolved to one per core;
/// InputError naming the option otherwise.
int updateThreadsOption(const std::string& value);

class DrlTraining {
public:
    /// `updateThreads`, if given, replaces agentProperties' sac.threads (which changes no result:
    /// rl/Gemm.hpp).
    DrlTraining(const std::filesystem::path& caseDir, bool resume,
                std::optional<int> updateThreads = std::nullopt);

    /// Trains to the planned episode count, printing a line per episode. Returns the episodes run.
    long run();

    const rl::AgentProperties& properties() const { return properties_; }
    std::filesystem::path outputDir() const { return output_; }
    std::vector<std::string> describe() const;
    const TrainingThroughput& throughput() const { return throughput_; }
    int stepsPerAction() const { return environments_.front()->stepsPerAction(); }

private:
    void writeCheckpointAndPolicy() const;
    /// What a checkpoint only fits: the number of environments and the sensors, one per line
    /// (written beside the checkpoint, compared on -resume).
    std::string setupRecord() const;
    void checkSetupForResume() const;
    /// Opens training/<name> for appending, after `header` and the rows whose first column is below `before`
    /// (none if the file is new); returns the kept rows.
    std::vector<std::vector<double>> startTable(std::ofstream& out, const std::string& name,
                                                const std::string& header, long before,
                                                std::size_t columns) const;
    /// training/<name>: the actor and the frozen lifter.
    void writePolicy(const std::string& name) const;
    void record(const rl::EpisodeSummary& episode);
    /// The deterministic evaluation: a row of evaluation.dat.
    void evaluate();

    std::filesystem::path case_, output_;
    rl::AgentProperties properties_;
    std::vector<std::unique_ptr<FlowControlEnvironment>> environments_;
    std::unique_ptr<rl::Agent> agent_;
    std::unique_ptr<rl::StateLifter> lifter_;
    std::ofstream curve_, diagnostics_, evaluation_;
    double wallOffset_ = 0.0;          // wall time of the run before a resume
    std::optional<double> bestReturn_; // of the deterministic evaluations so far (policy.best's)
    double wallStart_ = 0.0;
    TrainingThroughput throughput_;
    long firstEpisode_ = 0; // the agent's episodes when this run started
    long planned_ = 0;      // the episodes it ends with: training.episodes rounded up to whole rounds
};

} // namespace dfdrl
