#pragma once
// Proximal Policy Optimization with the clipped surrogate objective (Schulman, Wolski, Dhariwal, Radford &
// Klimov 2017, arXiv:1707.06347) and generalised advantage estimation (Schulman, Moritz, Levine, Jordan &
// Abbeel 2016, arXiv:1506.02438), on-policy, with a tanh-squashed Gaussian actor and a separate value
// network.
//
// Acting: a = tanh(u), u = mu(s) + sigma(s) eps, eps ~ N(0, I); the agent keeps (s, u, r, flags, s') per
// stream. The log standard deviation is state-dependent, the actor network's second head
// (rl/GaussianActor.hpp): the policy is then the same object as SAC's, so policy files, dfEval and the
// evaluation need nothing new (the 2017 paper's state-independent log std would be a parameter a policy file
// cannot hold; Tensorforce, which the 2019 cylinder study used, also computes it from the state).
//
// One update, after rolloutSteps steps of every stream (update()):
//   1. V_old(s_t) and log pi_old(u_t|s_t) of the whole batch with the networks that acted (before any step);
//   2. per stream, GAE (2016 eqs. 11-16; generalisedAdvantages()):
//        delta_t = r_t + gamma (1 - terminated_t) V(s'_t) - V_old(s_t)
//        A_t     = delta_t + gamma lambda (1 - ended_t) A_{t+1},   R_t = A_t + V_old(s_t)
//      where V(s'_t) = V_old(s_{t+1}) inside an episode, and the value of the next state itself (with the
//      state transform of now) at a time limit and at the end of the rollout; A is then normalised over the
//      batch;
//   3. `epochs` passes over the batch in a fresh random order, cut into `minibatches` minibatches; on
//      each, one Adam step of the actor on (2017 eq. 7, with the entropy bonus of eq. 9)
//        L_pi = -1/B sum min(rho A, clip(rho, 1 - eps, 1 + eps) A) - c_H 1/B sum H(pi(.|s)),
//        rho = pi(u|s) / pi_old(u|s),
//      and one of the value network on L_V = 1/B sum (V(s) - R)^2 / 2 (or its clipped form, ppoValueLoss),
//      each gradient scaled down to maxGradNorm if longer.  The actor and the value network are separate,
//      with optimisers of their own, so the value-loss coefficient of eq. 9 would only scale the value
//      network's learning rate and is left out.
// All random numbers (exploration noise, shuffling) come from the agent's own generator.
#include "rl/Adam.hpp"
#include "rl/Agent.hpp"

namespace dfdrl::rl {

/// Defaults: the PPO paper's MuJoCo settings (Schulman et al. 2017, Table 3: horizon 2048, Adam 3e-4, 10
/// epochs, minibatch 64 = 2048 / 32, gamma 0.99, lambda 0.95; section 6.1: clip 0.2, two hidden layers of 64,
/// no entropy bonus); gradient clipping at 0.5 as OpenAI Baselines' ppo2 and SB3 (the paper gives none).
/// docs/rl.md lists every key with its source.
struct PpoSettings {
    std::vector<int> actorHidden{64, 64};
    std::vector<int> valueHidden{64, 64};
    double actorLearningRate = 3e-4;
    double valueLearningRate = 3e-4;
    double gamma = 0.99;             // discount factor
    double lambda = 0.95;            // GAE lambda
    double clipRatio = 0.2;          // eps of the clipped ratio
    std::optional<double> valueClip; // clip of V - V_old in the value loss, in reward units; none: unclipped
    double entropyCoefficient = 0.0; // c_H
    int rolloutSteps = 2048;         // environment steps per stream between updates
    int epochs = 10;                 // passes over each batch
    int minibatches = 32;            // per pass
    double maxGradNorm = 0.5;        // Euclidean norm the gradients are clipped to; 0: no clipping

    /// The settings of the 2019 cylinder study (Rabault et al., J. Fluid Mech. 865; docs/rl.md gives the
    /// sources).
    static PpoSettings rabault2019();
    /// InputError naming the first setting out of its range.
    void validate() const;
};

/// One step of a stream's rollout, as GAE needs it.
struct GaeStep {
    double reward = 0.0;
    double value = 0.0;     // V(s_t)
    double nextValue = 0.0; // V(s'_t); not used when terminated
    bool terminated = false;
    bool ended = false; // terminated or truncated: the advantage does not reach across
};
/// A_t of GAE(gamma, lambda) for one stream's consecutive steps (the formula above).
std::vector<double> generalisedAdvantages(const std::vector<GaeStep>& steps, double gamma, double lambda);

/// What a policy-loss evaluation measured.
struct PpoPolicyLoss {
    double loss = 0.0;
    double entropy = 0.0;  // mean H
    double approxKl = 0.0; // mean (rho - 1) - log rho, an estimate of KL(pi_old || pi) that is never negative
    double clipFraction = 0.0; // share of samples whose ratio is outside [1 - eps, 1 + eps]
};
/// L_pi of a minibatch (columns) and, unless null, its gradient wrt the actor's parameters; the gradient of a
/// sample whose clipped term is the minimum is zero.
template <class S>
PpoPolicyLoss ppoPolicyLoss(const GaussianActor<S>& actor, const Eigen::Ref<const MatrixX<S>>& states,
                            const Eigen::Ref<const MatrixX<S>>& preSquash,
                            const Eigen::Ref<const RowVectorX<S>>& oldLogProb,
                            const Eigen::Ref<const RowVectorX<S>>& advantages, double clipRatio,
                            double entropyCoefficient, typename GaussianActor<S>::Workspace& ws,
                            VectorX<S>* gradient);
/// L_V = 1/B sum (V - R)^2 / 2, or with valueClip c the clipped form 1/B sum max((V - R)^2, (V_c - R)^2) / 2,
/// V_c = V_old + clip(V - V_old, -c, c); its gradient wrt the value network's parameters unless null.
template <class S>
double ppoValueLoss(const Mlp<S>& value, const Eigen::Ref<const MatrixX<S>>& states,
                    const Eigen::Ref<const RowVectorX<S>>& returns,
                    const Eigen::Ref<const RowVectorX<S>>& oldValues, std::optional<double> valueClip,
                    typename Mlp<S>::Workspace& ws, VectorX<S>* gradient);

class PpoAgent final : public Agent {
public:
    PpoAgent(int stateSize, int actionSize, const PpoSettings& settings, std::uint64_t seed);

    std::string algorithm() const override { return "PPO"; }
    std::string describe() const override;
    const PpoSettings& settings() const { return settings_; }

    /// A rollout per stream; changing their number with steps in the rollouts is an Error.
    void setStreams(int n) override;
    /// A sample of pi.
    Eigen::VectorXd explore(const Eigen::Ref<const Eigen::VectorXd>& state, int stream = 0) override;
    void observe(const Experience& step, int stream = 0) override;
    void setStateTransform(const StateTransform& t) override;
    /// update() once every stream's rollout is full.
    std::optional<std::vector<double>> learn() override;
    /// "policyLoss valueLoss entropy approxKl clipFraction actorGradNorm valueGradNorm": means over the
    /// update's minibatch steps (the gradient norms before clipping).
    const std::vector<std::string>& diagnosticNames() const override;
    /// The update on the full rollouts (steps 1-3 above); returns the diagnostics.  A value that is not
    /// finite is a DivergenceError naming it.
    std::vector<double> update();

    const GaussianActor<Real>& actor() const override { return actor_; }
    void setActor(const GaussianActor<Real>& actor) override;
    const Mlp<Real>& valueNetwork() const { return value_; }
    /// Steps in stream `stream`'s rollout.
    int rolloutSize(int stream) const { return rollouts_.at(static_cast<std::size_t>(stream)).size; }

    /// Networks, optimisers, the unfinished rollouts, random state and counters.
    void write(BinaryWriter& out) const override;
    void read(BinaryReader& in) override;

private:
    struct Rollout {
        MatrixX<Real> states;     // the networks' inputs acted on, stateSize x rolloutSteps
        MatrixX<Real> preSquash;  // u, actionSize x rolloutSteps
        MatrixX<Real> nextStates; // the stored next states
        Eigen::RowVectorXd rewards;
        std::vector<std::uint8_t> terminated, ended;
        int size = 0;
    };
    Rollout emptyRollout() const;
    /// f(data, rows) for each of a rollout's arrays (of r.size columns), in file order: write and read share
    /// it.
    template <class R, class F> static void forEachArray(R& r, F&& f);
    /// The value network on stored states, through the state transform.
    RowVectorX<Real> valuesOfStored(const MatrixX<Real>& stored) const;

    PpoSettings settings_;
    Rng rng_;
    GaussianActor<Real> actor_;
    Mlp<Real> value_;
    Adam<Real> actorOptimiser_, valueOptimiser_;
    std::vector<Rollout> rollouts_;
    std::vector<VectorX<Real>> pendingState_, pendingPreSquash_; // from explore() to observe(), per stream
    VectorX<Real> stateShift_, stateScale_;                      // the state transform; empty = identity
};

} // namespace dfdrl::rl
