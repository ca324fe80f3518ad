#pragma once
// The agent dictionary of a case (constant/agentProperties, YAML): the algorithm and its
// settings, the state lifting, and how long and how wide to train.  Every key is optional; the
// defaults are the paper's (Table A2; docs/rl.md says where each comes from).
//
//   algorithm: SAC             # SAC | PPO (agents() below); only that algorithm's block (sac: or ppo:) may
//   be given state:
//     type: dynamicFeature     # dynamicFeature (the paper's DF-SAC) | vanilla (current readings only)
//     history: 30              # M rows (dynamicFeature only)
//     sensorScale: 1           # α, the sensor columns' scale
//     actionScale: 1           # β, the action columns' scale (dynamicFeature only)
//     standardisation: running # none | window (over the state's own rows, the paper's code) | running
//   sac:
//     actorHidden: [512, 512]
//     criticHidden: [512, 512]
//     actorLearningRate: 3.0e-4
//     criticLearningRate: 2.0e-4
//     gamma: 0.97
//     tau: 0.005
//     alpha: 0.2               # temperature (fixed unless autoAlpha)
//     autoAlpha: false
//     targetEntropy: -1        # autoAlpha only; default −dim(A)
//     alphaLearningRate: 3.0e-4
//     batchSize: 512
//     bufferSize: 100000
//     warmupSteps: 1000        # environment steps of uniform random actions before learning
//     updatesPerStep: 1
//     nStep: 1
//     threads: auto            # for the updates' products: auto (one per core) or a number; same result
//   ppo:                       # algorithm: PPO only (rl/PpoAgent.hpp; docs/rl.md gives every default's
//   source)
//     preset: rabault2019      # optional: start from the 2019 cylinder study's settings, then the keys below
//     actorHidden: [64, 64]
//     valueHidden: [64, 64]
//     actorLearningRate: 3.0e-4
//     valueLearningRate: 3.0e-4
//     gamma: 0.99
//     lambda: 0.95             # GAE
//     clipRatio: 0.2
//     valueClip: 0.2           # optional; unclipped value loss without it
//     entropyCoefficient: 0
//     rolloutSteps: 2048       # environment steps per environment between updates
//     epochs: 10
//     minibatches: 32          # per epoch
//     maxGradNorm: 0.5         # 0: no clipping
//   training:
//     episodes: 200
//     environments: 2          # side by side, one thread (core) each
//     seed: 0
//     checkpointInterval: 10   # episodes between checkpoints (and policy files)
//     evaluationInterval: 20   # episodes between deterministic evaluations (0: none)
//     evaluationEpisodes: 1    # episodes per evaluation
//
// The agent knows nothing of the plant: which sensors it sees and what it is rewarded for are
// the environment's settings (for the cylinder: constant/sensorProperties and controlProperties).
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/Registry.hpp"
#include "io/Dictionary.hpp"
#include "rl/PpoAgent.hpp"
#include "rl/SacAgent.hpp"
#include "rl/StateLifter.hpp"

namespace dfdrl::rl {

struct TrainingPlan {
    long episodes = 200;
    int environments = 2;
    std::uint64_t seed = 0;
    long checkpointInterval = 10;
    long evaluationInterval = 20; // episodes between deterministic evaluations; 0 = none
    int evaluationEpisodes = 1;   // episodes per evaluation
};

struct AgentProperties {
    std::string algorithm = "SAC";
    std::string stateType = "dynamicFeature";
    StateLifterSettings lifter;
    SacSettings sac;
    PpoSettings ppo;
    TrainingPlan training;

    /// Reads the dictionary (and checks that every key was used); InputError naming file:line:key.
    static AgentProperties read(const Dictionary& d);
    static AgentProperties readFile(const std::filesystem::path& file);
};

/// The SAC updates' threads as `sac.threads` and `dfTrain -threads` give them: `auto` (nothing: one per core)
/// or a whole number from 1 to WorkerPool::maxThreads; std::invalid_argument saying what was expected
/// otherwise.
std::optional<int> parseThreads(const std::string& word);

/// The agents by the name `algorithm:` gives, each built from its settings in AgentProperties, for states and
/// actions of the given sizes, seeded with training.seed.
using AgentRegistry = Registry<Agent, const AgentProperties&, int, int>;
const AgentRegistry& agents();
/// agents().create(p.algorithm, ...).
std::unique_ptr<Agent> makeAgent(const AgentProperties& p, int stateSize, int actionSize);

} // namespace dfdrl::rl
