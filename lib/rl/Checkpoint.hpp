#pragma once
// Training checkpoints and deployable policy files (format: rl/BinaryFile.hpp).
//
// A checkpoint holds everything a training needs to go on bit for bit: the name of the agent's algorithm, the
// state lifter's settings and statistics, and what the agent writes (rl/Agent.hpp; for SAC the five networks,
// the four Adam states, log alpha, the replay buffer, its random-number state and counters).  The
// environment's state is not in it: the training loop resumes at an episode start, and each episode's
// environment seed derives from the training seed and the episode count.
// A policy file holds what a controller needs and nothing more: the actor and the lifter, with their sizes.
#include <filesystem>

#include "rl/Agent.hpp"
#include "rl/StateLifter.hpp"

namespace dfdrl::rl {

void writeCheckpoint(const std::filesystem::path& file, const Agent& agent, const StateLifter& lifter);
/// Restores `agent` and `lifter` (built with the same sizes as the ones written; the lifter's settings are
/// taken from the file).  A checkpoint of another algorithm is an InputError naming the file and both
/// algorithms (one without the record, from before there was a choice, is SAC's). IOError naming the file for
/// a missing, truncated, corrupted or unfitting file; the whole file is checked (size, checksum) before
/// anything is changed, but an agent whose sizes do not fit may be left partly overwritten.  A checkpoint of
/// a standardised training from before the standardisation modes is refused (its buffer holds states scaled
/// with drifting statistics).
void readCheckpoint(const std::filesystem::path& file, Agent& agent, StateLifter& lifter);

/// The deployable controller: the deterministic actor behind the lifter whose statistics it was trained with.
struct Policy {
    GaussianActor<Real> actor;
    StateLifter lifter;

    int observationSize() const { return lifter.nSensors(); }
    int actionSize() const { return actor.actionSize(); }
};

void writePolicy(const std::filesystem::path& file, const GaussianActor<Real>& actor,
                 const StateLifter& lifter);
/// Reads a policy file, or an exported policy (NAME.json, rl/PolicyExport.hpp); IOError naming the file if it
/// is unreadable, truncated or corrupted.
Policy readPolicy(const std::filesystem::path& file);
/// Reads a policy and checks it fits an environment with these sizes; InputError stating both otherwise.
Policy readPolicy(const std::filesystem::path& file, int observationSize, int actionSize);
/// Puts a policy file's actor and lifter statistics into a training setup (to continue from a policy);
/// InputError stating both sizes when the file's observation, action or state size differs.
void loadPolicy(const std::filesystem::path& file, Agent& agent, StateLifter& lifter);

} // namespace dfdrl::rl
