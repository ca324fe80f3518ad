#pragma once
// The generic training loop of Algorithm 1, for any agent (rl/Agent.hpp), and a deterministic evaluation.
// Everything it changes is passed in (agent, environments, lifter); it keeps no state of its own between
// calls:
//   lifter.reset(env.reset(seed)); D = lifter.storedState()
//   loop { a = agent.explore(lifter.state()); step = env.step(a); lifter.push(step.observation, a);
//          D' = lifter.storedState(); agent.observe({D, a, r, D', ...});
//          agent.setStateTransform(lifter.transform()); agent.learn(); D = D' }
// The agent gets stored states, to map to the networks' inputs with the statistics of when it learns (the
// identity unless the standardisation is running; rl/StateLifter.hpp).
// With N environments, N episodes run side by side: at every step the agent chooses the N actions, the N
// environments step at once (one thread each: the expensive part, e.g. a CFD solve), and then the agent
// lifts, remembers and learns from the N results one environment after the other.  All the agent's work stays
// on the calling thread in a fixed order, so a run is reproducible for a given seed and N.  The lifter keeps
// one history per environment and one set of statistics (StateLifter::setStreams).
#include <functional>
#include <limits>
#include <map>
#include <vector>

#include "rl/Agent.hpp"
#include "rl/Environment.hpp"
#include "rl/StateLifter.hpp"

namespace dfdrl::rl {

struct TrainSettings {
    long maxEnvSteps =
        std::numeric_limits<long>::max(); // total, counted by the agent (a resumed run goes on)
    long maxEpisodes = std::numeric_limits<long>::max(); // total, counted by the agent
    std::uint64_t seed = 0; // episode e resets the environment with deriveSeed(seed, e)
};

struct EpisodeSummary {
    long episode = 0;    // 0-based index
    int environment = 0; // which of the environments ran it
    long envSteps = 0;   // agent's total after this episode
    int length = 0;
    double episodeReturn = 0.0;
    // Means over the episode's steps that updated the agent of what Agent::learn() returned, in the order of
    // Agent::diagnosticNames(); empty if none did.
    std::vector<double> updateMeans;
    long updates = 0;                     // steps of this episode that updated the agent
    void addStep(const StepResult& step); // return, length, info sums
    void addUpdate(const std::vector<double>& diagnostics);
    void finish();                           // sums -> means
    std::map<std::string, double> infoMeans; // mean over the episode's steps of each StepResult::info entry
    // Wall time of the round this episode ran in: stepping the environments (side by side) and the
    // agent's work (acting, lifting, learning), both in seconds.
    double environmentSeconds = 0.0;
    double agentSeconds = 0.0;
};

using EpisodeCallback = std::function<void(const EpisodeSummary&)>;

/// Runs rounds of N = envs.size() side-by-side episodes while the agent's totals are below both limits
/// (a round that starts below them runs to its end); episodes are never cut, so a checkpoint taken between
/// two calls resumes exactly.  Episode e (in the agent's count) resets its environment with
/// deriveSeed(seed, e).  The environments must have episodes of equal length (they are stepped in lockstep).
/// Sets the lifter's and the agent's streams to N.  `onEpisode` is called in episode order after each round.
void train(Agent& agent, const std::vector<Environment*>& envs, StateLifter& lifter,
           const TrainSettings& settings, const EpisodeCallback& onEpisode = {});
/// The same with one environment.
void train(Agent& agent, Environment& env, StateLifter& lifter, const TrainSettings& settings,
           const EpisodeCallback& onEpisode = {});

/// `nEpisodes` episodes with the deterministic action tanh(mu), the environment reset with deriveSeed(seed,
/// k), and a frozen copy of the lifter (so that evaluation changes no statistics): episode k, return, length
/// and info means of each (no updates, no times).
std::vector<EpisodeSummary> evaluateEpisodes(const GaussianActor<Real>& actor, Environment& env,
                                             const StateLifter& lifter, int nEpisodes, std::uint64_t seed);
/// Their returns.
std::vector<double> evaluate(const GaussianActor<Real>& actor, Environment& env, const StateLifter& lifter,
                             int nEpisodes, std::uint64_t seed);

} // namespace dfdrl::rl
