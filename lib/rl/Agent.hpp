#pragma once
// A learning agent as the training loop (rl/Training.hpp), checkpoints (rl/Checkpoint.hpp) and dfTrain drive
// it, whatever its algorithm; `algorithm:` in constant/agentProperties picks one by name (agents() in
// rl/AgentProperties.hpp).  Every agent's policy is a tanh-squashed GaussianActor, so policy files, dfEval
// and the deterministic evaluation do not depend on the algorithm.
//
// With N environments side by side (N streams, setStreams), one step of the loop is
//   a_i = explore(state_i, i) for every i;  the environments step;
//   for every i: observe(step_i, i); setStateTransform(lifter.transform()); learn()
// always in this order, so that an agent's random numbers are drawn in a fixed order (a seed reproduces a
// run).
#include <optional>
#include <string>
#include <vector>

#include "rl/BinaryFile.hpp"
#include "rl/GaussianActor.hpp"
#include "rl/StateLifter.hpp"

namespace dfdrl::rl {

/// One environment step of one stream, in the lifter's stored states.
struct Experience {
    Eigen::VectorXd state;
    Eigen::VectorXd action; // in [-1, 1]^n, the agent's side
    double reward = 0.0;
    Eigen::VectorXd nextState;
    bool terminated = false; // the episode ended in a terminal state: its value is zero
    bool truncated = false;  // the episode was cut (a time limit): the next state still has a value
};

/// The checks of an agent's Settings::validate(): an InputError "<algorithm> setting <name> = <value> is out
/// of range: <range>" for the first that fails.
class SettingCheck {
public:
    explicit SettingCheck(std::string algorithm) : algorithm_(std::move(algorithm)) {}
    void operator()(bool ok, const char* name, const std::string& value, const char* range) const;
    /// Hidden-layer widths, which must be positive.
    void layers(const std::vector<int>& widths, const char* name) const;

private:
    std::string algorithm_;
};

class Agent {
public:
    struct Counters {
        long envSteps = 0;
        long updates = 0; // gradient steps
        long episodes = 0;
    };

    virtual ~Agent() = default;

    /// The name `algorithm:` selects it by ("SAC", "PPO"); checkpoints record it.
    virtual std::string algorithm() const = 0;
    /// Its settings on one line, for the log.
    virtual std::string describe() const = 0;
    int stateSize() const { return actor().stateSize(); }
    int actionSize() const { return actor().actionSize(); }

    /// The number of environments stepped side by side, each with its own stream of experience.
    virtual void setStreams(int n) = 0;
    /// The exploration action for `state` (the networks' input) of stream `stream`.
    virtual Eigen::VectorXd explore(const Eigen::Ref<const Eigen::VectorXd>& state, int stream = 0) = 0;
    /// The deterministic action tanh(mu(state)).
    Eigen::VectorXd act(const Eigen::Ref<const Eigen::VectorXd>& state) const;
    /// Records the step that followed the last explore() of `stream`.
    virtual void observe(const Experience& step, int stream = 0) = 0;
    /// How stored states become the networks' inputs (StateLifter::transform(); the identity until set).
    virtual void setStateTransform(const StateTransform& t) = 0;
    /// Counts one environment step and learns if the algorithm says so now; returns the diagnostics of what
    /// it did (in the order of diagnosticNames()), none if it did not learn.
    virtual std::optional<std::vector<double>> learn() = 0;
    virtual const std::vector<std::string>& diagnosticNames() const = 0;
    void countEpisode() { ++counters_.episodes; }
    const Counters& counters() const { return counters_; }

    /// The policy: what policy files hold and evaluations run.
    virtual const GaussianActor<Real>& actor() const = 0;
    /// Replaces it (to continue from a policy file); the layer sizes must match.
    virtual void setActor(const GaussianActor<Real>& actor) = 0;

    /// Everything a resumed training needs except the settings (the reader must have been built with the same
    /// sizes and settings).
    virtual void write(BinaryWriter& out) const = 0;
    virtual void read(BinaryReader& in) = 0;

protected:
    /// mine = given, if their layer sizes match (an InputError stating both otherwise).
    static void replaceActor(GaussianActor<Real>& mine, const GaussianActor<Real>& given);
    /// The generator's state and the counters (in the layout of SAC's checkpoints since the first version).
    void writeRandomStateAndCounters(BinaryWriter& out, const Rng& rng) const;
    void readRandomStateAndCounters(BinaryReader& in, Rng& rng);

    Counters counters_;
};

} // namespace dfdrl::rl
