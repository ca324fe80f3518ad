#pragma once
// A Soft Actor-Critic agent (Haarnoja et al. 2018b, Algorithm 1) with twin critics, Polyak-averaged target
// critics, a fixed or automatically tuned temperature, n-step returns and a uniform replay buffer.
//
// One gradient step (update()), in Tianshou's order (the library the paper used):
//   1. draw a minibatch of B transitions from the buffer, and map its stored states to the networks' inputs
//      with the current state transform (running standardisation, rl/StateLifter.hpp);
//   2. y = r + gamma^k (1 - d) (min_i Qbar_i(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s')
//   3. one Adam step on each critic for J_Q(theta_i) = 1/B sum (Q_i(s, a) - y)^2 / 2
//   4. one Adam step on the actor for J_pi(phi) = 1/B sum (alpha log pi(a~|s) - min_i Q_i(s, a~))
//   5. with automatic temperature, one Adam step on log alpha for
//      J(alpha) = -1/B sum log alpha (log pi(a~|s) + Hbar)   (2018b eq. 18 in the log-alpha form of SB3 and
//      Tianshou; log pi from step 4, target entropy Hbar = -dim(A) by default)
//   6. theta_bar_i <- (1 - tau) theta_bar_i + tau theta_i.
// Acting: uniform random actions in [-1, 1]^n during the first warmupSteps environment steps, then samples
// of pi; act() gives the deterministic tanh(mu) for evaluation.  All random numbers come from the agent's own
// generator, so a seed makes a run bit-reproducible; the environment's are its own.
// The update's matrix products are split over `threads` threads (rl/Gemm.hpp), with the same result to the
// bit for any number: the setting changes the time of an update, never what it computes.
#include "rl/Adam.hpp"
#include "rl/Agent.hpp"
#include "rl/ReplayBuffer.hpp"
#include "rl/SacNetworks.hpp"
#include "rl/StateLifter.hpp"
#include "rl/WorkerPool.hpp"

namespace dfdrl::rl {

/// Defaults from the paper's Table A2 (networks, learning rates, gamma, alpha) and, for what it does not
/// give, from its DF example code (buffer 100 000, batch 512; see docs/rl.md).
struct SacSettings {
    std::vector<int> actorHidden{512, 512};
    std::vector<int> criticHidden{512, 512};
    double actorLearningRate = 3e-4;
    double criticLearningRate = 2e-4;
    double alphaLearningRate = 3e-4;     // Adam on log alpha (automatic temperature only)
    double gamma = 0.97;                 // discount factor
    double tau = 0.005;                  // Polyak coefficient of the target critics
    double alpha = 0.2;                  // temperature; the initial one with automatic tuning
    bool autoAlpha = false;              // tune alpha for a target entropy
    std::optional<double> targetEntropy; // Hbar; default -dim(A)
    int batchSize = 512;
    long bufferSize = 100000;
    long warmupSteps = 1000;    // environment steps with uniform random actions before learning starts
    int updatesPerStep = 1;     // gradient steps per environment step
    int nStep = 1;              // n-step returns
    std::optional<int> threads; // for the updates' products; default std::thread::hardware_concurrency()

    /// threads, or its default (at least 1, at most WorkerPool::maxThreads).
    int updateThreads() const;
    /// InputError naming the first setting out of its range.
    void validate() const;
};

/// What one gradient step measured (the training diagnostics).
struct UpdateStats {
    std::array<double, 2> criticLoss{}; // J_Q of each critic, before its step
    double actorLoss = 0.0;             // J_pi, before the step
    double meanQ = 0.0;                 // 1/B sum min_i Q_i(s, a~), a~ ~ pi(.|s): what the actor climbs
    double alpha = 0.0;                 // after the temperature step
    double entropy = 0.0;               // -mean log pi of the actor step's samples
    std::array<double, 2> criticGradientNorm{}; // Euclidean norms of dJ_Q/dtheta_i
    double actorGradientNorm = 0.0;             // and of dJ_pi/dphi

    /// The names of values(), in order: "criticLoss1 criticLoss2 actorLoss meanQ alpha entropy
    /// criticGradNorm1 criticGradNorm2 actorGradNorm".
    static const std::vector<std::string>& names();
    std::vector<double> values() const;
};

class SacAgent final : public Agent {
public:
    SacAgent(int stateSize, int actionSize, const SacSettings& settings, std::uint64_t seed);

    std::string algorithm() const override { return "SAC"; }
    std::string describe() const override;
    const SacSettings& settings() const { return settings_; }

    /// One n-step collector per stream (rl/ReplayBuffer.hpp).
    void setStreams(int n) override;
    /// The exploration action for `state`: uniform in [-1, 1]^n during warm-up, else a sample of pi (the same
    /// for every stream).
    Eigen::VectorXd explore(const Eigen::Ref<const Eigen::VectorXd>& state, int stream = 0) override;
    /// Passes the step through the stream's n-step collector into the replay buffer.
    void observe(const Experience& step, int stream = 0) override;
    void remember(const Transition& t) { buffer_.add(t); }
    /// onEnvStep(), its statistics as UpdateStats::values().
    std::optional<std::vector<double>> learn() override;
    const std::vector<std::string>& diagnosticNames() const override { return UpdateStats::names(); }
    /// Counts one environment step and, once warm-up is over and the buffer holds a batch, performs
    /// updatesPerStep gradient steps; returns the statistics of the last one (none if no update ran).
    std::optional<UpdateStats> onEnvStep();
    /// One gradient step (the buffer must not be empty).  A loss, Q, alpha, entropy or gradient norm that is
    /// not finite stops it with a DivergenceError naming the update and the quantity.
    UpdateStats update();
    /// How minibatches of stored states become the networks' inputs (StateLifter::transform(); the identity
    /// until set).  The training loop sets it from the lifter before each step's updates.
    void setStateTransform(const StateTransform& t) override;

    double alpha() const;
    const ReplayBuffer& buffer() const { return buffer_; }
    const SacNetworks<Real>& networks() const { return networks_; }
    const GaussianActor<Real>& actor() const override { return networks_.actor(); }
    void setActor(const GaussianActor<Real>& actor) override;

    /// The networks, optimisers, replay buffer, random state and counters (learning rates may differ in the
    /// reader's settings).  Pending n-step steps are not written: a checkpoint is taken between episodes.
    void write(BinaryWriter& out) const override;
    void read(BinaryReader& in) override;

private:
    SacSettings settings_;
    Rng rng_;
    SacNetworks<Real> networks_;
    std::array<Adam<Real>, 2> criticOptimisers_;
    Adam<Real> actorOptimiser_;
    Adam<Real> alphaOptimiser_;
    VectorX<Real> logAlpha_; // one entry: Adam works on vectors
    ReplayBuffer buffer_;
    std::vector<NStepCollector> collectors_; // one per stream
    VectorX<Real> stateShift_, stateScale_;  // the state transform; empty = identity
    // Reused every update.
    SacBatch<Real> batch_;
    MatrixX<Real> noise_;
    VectorX<Real> gradient_;
    std::unique_ptr<WorkerPool> workers_; // the update's threads; the networks' workspaces point to it
};

} // namespace dfdrl::rl
