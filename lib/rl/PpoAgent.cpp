#include "rl/PpoAgent.hpp"

#include <cmath>
#include <numeric>

#include <fmt/ranges.h>

namespace dfdrl::rl {

namespace {

/// g <- g maxNorm / |g| if |g| > maxNorm > 0; returns |g| before.
template <class S> double clipNorm(VectorX<S>& g, double maxNorm) {
    const double norm = double(g.norm());
    if (maxNorm > 0 && norm > maxNorm)
        g *= static_cast<S>(maxNorm / norm);
    return norm;
}

GaussianActor<Real> makeActor(int stateSize, int actionSize, const PpoSettings& s, Rng& rng) {
    s.validate();
    if (stateSize < 1 || actionSize < 1)
        throw InputError(fmt::format("PPO agent: state size ({}) and action size ({}) must be positive",
                                     stateSize, actionSize));
    return GaussianActor<Real>(stateSize, actionSize, s.actorHidden, rng);
}

} // namespace

PpoSettings PpoSettings::rabault2019() {
    // Rabault et al. 2019, their repository jerabaul29/Cylinder2DFlowControlDRL,
    // Cylinder2DFlowControlWithRL/ANN_controlled_flow_learning/perform_learning.py (Tensorforce 0.4
    // PPOAgent):
    PpoSettings s;
    s.actorHidden = {512, 512};  // network_spec: two dense layers of 512
    s.valueHidden = {32, 32};    // baseline: mlp, sizes [32, 32]
    s.actorLearningRate = 1e-3;  // step_optimizer: adam, learning_rate 1e-3
    s.valueLearningRate = 1e-3;  // baseline_optimizer: adam, learning_rate 1e-3
    s.lambda = 0.97;             // gae_lambda
    s.clipRatio = 0.2;           // likelihood_ratio_clipping
    s.entropyCoefficient = 0.01; // entropy_regularization
    s.rolloutSteps = 20 * 80;    // update_mode: batch_size 20 episodes of nb_actuations = 80 actions (env.py)
    // optimization_steps 25 on a subsampling_fraction 0.2 of the batch: 25 steps of a fifth, here 5 epochs
    // of 5.
    s.epochs = 5;
    s.minibatches = 5;
    s.maxGradNorm = 0.0; // no gradient clipping in their optimisers
    // gamma: not set in their script (Tensorforce's default; docs/rl.md); valueClip none (Tensorforce clips
    // none).
    return s;
}

void PpoSettings::validate() const {
    const SettingCheck check("PPO");
    check.layers(actorHidden, "actorHidden");
    check.layers(valueHidden, "valueHidden");
    check(actorLearningRate > 0, "actorLearningRate", fmt::format("{}", actorLearningRate), "> 0");
    check(valueLearningRate > 0, "valueLearningRate", fmt::format("{}", valueLearningRate), "> 0");
    check(gamma >= 0 && gamma <= 1, "gamma", fmt::format("{}", gamma), "[0, 1]");
    check(lambda >= 0 && lambda <= 1, "lambda", fmt::format("{}", lambda), "[0, 1]");
    check(clipRatio > 0 && clipRatio < 1, "clipRatio", fmt::format("{}", clipRatio), "(0, 1)");
    check(!valueClip || *valueClip > 0, "valueClip", fmt::format("{}", valueClip.value_or(0)), "> 0");
    check(entropyCoefficient >= 0, "entropyCoefficient", fmt::format("{}", entropyCoefficient), ">= 0");
    check(rolloutSteps >= 1, "rolloutSteps", fmt::format("{}", rolloutSteps), ">= 1");
    check(epochs >= 1, "epochs", fmt::format("{}", epochs), ">= 1");
    check(minibatches >= 1 && minibatches <= rolloutSteps, "minibatches", fmt::format("{}", minibatches),
          "[1, rolloutSteps]");
    check(maxGradNorm >= 0, "maxGradNorm", fmt::format("{}", maxGradNorm), ">= 0 (0: no clipping)");
}

std::vector<double> generalisedAdvantages(const std::vector<GaeStep>& steps, double gamma, double lambda) {
    std::vector<double> advantages(steps.size());
    double next = 0.0; // A_{t+1}
    for (std::size_t k = steps.size(); k-- > 0;) {
        const GaeStep& s = steps[k];
        const double delta = s.reward + (s.terminated ? 0.0 : gamma * s.nextValue) - s.value;
        next = delta + (s.ended ? 0.0 : gamma * lambda * next);
        advantages[k] = next;
    }
    return advantages;
}

template <class S>
PpoPolicyLoss ppoPolicyLoss(const GaussianActor<S>& actor, const Eigen::Ref<const MatrixX<S>>& states,
                            const Eigen::Ref<const MatrixX<S>>& preSquash,
                            const Eigen::Ref<const RowVectorX<S>>& oldLogProb,
                            const Eigen::Ref<const RowVectorX<S>>& advantages, double clipRatio,
                            double entropyCoefficient, typename GaussianActor<S>::Workspace& ws,
                            VectorX<S>* gradient) {
    actor.likelihood(states, preSquash, ws);
    const Eigen::Index batch = states.cols();
    const double b = double(batch);
    RowVectorX<S> logProbGradient(batch);
    PpoPolicyLoss result;
    for (Eigen::Index j = 0; j < batch; ++j) {
        const double logRatio = double(ws.logProb()[j]) - double(oldLogProb[j]);
        const double rho = std::exp(logRatio), a = double(advantages[j]);
        const double clipped = std::clamp(rho, 1.0 - clipRatio, 1.0 + clipRatio);
        // The unclipped term is the minimum (and carries the gradient) unless the ratio has left the range in
        // the direction the advantage pushes it.
        const bool unclippedIsMin = rho * a <= clipped * a;
        result.loss -= std::min(rho * a, clipped * a) / b;
        logProbGradient[j] = static_cast<S>(unclippedIsMin ? -rho * a / b : 0.0);
        result.approxKl += (rho - 1.0 - logRatio) / b;
        result.clipFraction += (std::abs(rho - 1.0) > clipRatio ? 1.0 : 0.0) / b;
        result.entropy += double(ws.entropy()[j]) / b;
    }
    result.loss -= entropyCoefficient * result.entropy;
    if (gradient) {
        const RowVectorX<S> entropyGradient =
            RowVectorX<S>::Constant(batch, static_cast<S>(-entropyCoefficient / b));
        actor.backwardLikelihood(ws, logProbGradient, entropyGradient, *gradient);
    }
    return result;
}

template <class S>
double ppoValueLoss(const Mlp<S>& value, const Eigen::Ref<const MatrixX<S>>& states,
                    const Eigen::Ref<const RowVectorX<S>>& returns,
                    const Eigen::Ref<const RowVectorX<S>>& oldValues, std::optional<double> valueClip,
                    typename Mlp<S>::Workspace& ws, VectorX<S>* gradient) {
    const MatrixX<S>& v = value.forward(states, ws);
    const Eigen::Index batch = states.cols();
    const double b = double(batch);
    MatrixX<S> outputGradient(1, batch);
    double loss = 0.0;
    for (Eigen::Index j = 0; j < batch; ++j) {
        const double vj = double(v(0, j)), r = double(returns[j]);
        double error = vj - r, slope = 1.0; // d(error)/dV
        if (valueClip) {
            const double change = vj - double(oldValues[j]);
            const double clippedError =
                double(oldValues[j]) + std::clamp(change, -*valueClip, *valueClip) - r;
            if (clippedError * clippedError > error * error) {
                error = clippedError;
                slope = std::abs(change) < *valueClip ? 1.0 : 0.0;
            }
        }
        loss += 0.5 * error * error / b;
        outputGradient(0, j) = static_cast<S>(error * slope / b);
    }
    if (gradient)
        value.backward(ws, outputGradient, gradient);
    return loss;
}

// The agent runs them in Real, the gradient checks in double.
#define DFDRL_PPO_LOSSES(S)                                                                                  \
    template PpoPolicyLoss ppoPolicyLoss<S>(                                                                 \
        const GaussianActor<S>&, const Eigen::Ref<const MatrixX<S>>&, const Eigen::Ref<const MatrixX<S>>&,   \
        const Eigen::Ref<const RowVectorX<S>>&, const Eigen::Ref<const RowVectorX<S>>&, double, double,      \
        GaussianActor<S>::Workspace&, VectorX<S>*);                                                          \
    template double ppoValueLoss<S>(                                                                         \
        const Mlp<S>&, const Eigen::Ref<const MatrixX<S>>&, const Eigen::Ref<const RowVectorX<S>>&,          \
        const Eigen::Ref<const RowVectorX<S>>&, std::optional<double>, Mlp<S>::Workspace&, VectorX<S>*);
DFDRL_PPO_LOSSES(float)
DFDRL_PPO_LOSSES(double)
#undef DFDRL_PPO_LOSSES

PpoAgent::PpoAgent(int stateSize, int actionSize, const PpoSettings& settings, std::uint64_t seed)
    : settings_(settings), rng_(seed), actor_(makeActor(stateSize, actionSize, settings, rng_)),
      value_(stateSize, settings.valueHidden, 1, rng_),
      actorOptimiser_(actor_.network().nParameters(), {settings.actorLearningRate}),
      valueOptimiser_(value_.nParameters(), {settings.valueLearningRate}) {
    setStreams(1);
}

std::string PpoAgent::describe() const {
    const PpoSettings& s = settings_;
    return fmt::format(
        "actor {} value {}, lr {:g}/{:g}, gamma {:g}, lambda {:g}, clip {:g}, entropy {:g}, rollouts of "
        "{} steps, {} epochs of {} minibatches, gradient norm {}",
        fmt::join(s.actorHidden, "x"), fmt::join(s.valueHidden, "x"), s.actorLearningRate,
        s.valueLearningRate, s.gamma, s.lambda, s.clipRatio, s.entropyCoefficient, s.rolloutSteps, s.epochs,
        s.minibatches, s.maxGradNorm > 0 ? fmt::format("{:g}", s.maxGradNorm) : "unclipped");
}

template <class R, class F> void PpoAgent::forEachArray(R& r, F&& f) {
    f(r.states.data(), r.states.rows());
    f(r.preSquash.data(), r.preSquash.rows());
    f(r.nextStates.data(), r.nextStates.rows());
    f(r.rewards.data(), 1);
    f(r.terminated.data(), 1);
    f(r.ended.data(), 1);
}

PpoAgent::Rollout PpoAgent::emptyRollout() const {
    const int t = settings_.rolloutSteps;
    Rollout r;
    r.states.resize(stateSize(), t);
    r.preSquash.resize(actionSize(), t);
    r.nextStates.resize(stateSize(), t);
    r.rewards.resize(t);
    r.terminated.resize(static_cast<std::size_t>(t));
    r.ended.resize(static_cast<std::size_t>(t));
    return r;
}

void PpoAgent::setStreams(int n) {
    if (static_cast<std::size_t>(n) == rollouts_.size())
        return;
    for (const Rollout& r : rollouts_)
        if (r.size > 0)
            throw Error(fmt::format("PPO agent: {} streams asked for while the rollouts of {} are unfinished",
                                    n, rollouts_.size()));
    rollouts_.assign(static_cast<std::size_t>(n), emptyRollout());
    pendingState_.assign(static_cast<std::size_t>(n), VectorX<Real>());
    pendingPreSquash_.assign(static_cast<std::size_t>(n), VectorX<Real>());
}

void PpoAgent::setStateTransform(const StateTransform& t) {
    if (!t.identity() && (t.shift.size() != stateSize() || t.scale.size() != stateSize()))
        throw Error(fmt::format("PPO agent: a state transform of size {} for states of size {}",
                                t.shift.size(), stateSize()));
    stateShift_ = t.shift.cast<Real>();
    stateScale_ = t.scale.cast<Real>();
}

Eigen::VectorXd PpoAgent::explore(const Eigen::Ref<const Eigen::VectorXd>& state, int stream) {
    MatrixX<Real> noise(actionSize(), 1);
    rng_.fillNormal(noise);
    GaussianActor<Real>::Workspace ws;
    actor_.sample(state.cast<Real>(), noise, ws);
    const auto i = static_cast<std::size_t>(stream);
    pendingState_.at(i) = state.cast<Real>();
    pendingPreSquash_.at(i) = ws.preSquash().col(0);
    return ws.action().col(0).cast<double>();
}

void PpoAgent::observe(const Experience& step, int stream) {
    const auto i = static_cast<std::size_t>(stream);
    Rollout& r = rollouts_.at(i);
    if (pendingState_.at(i).size() == 0)
        throw Error(fmt::format("PPO agent: a step of stream {} without an action explored for it", stream));
    if (r.size == settings_.rolloutSteps)
        throw Error(fmt::format("PPO agent: stream {} is full ({} steps) and has not been learnt from",
                                stream, r.size));
    const int t = r.size++;
    r.states.col(t) = pendingState_[i];
    r.preSquash.col(t) = pendingPreSquash_[i];
    r.nextStates.col(t) = step.nextState.cast<Real>();
    r.rewards[t] = step.reward;
    r.terminated[static_cast<std::size_t>(t)] = step.terminated ? 1 : 0;
    r.ended[static_cast<std::size_t>(t)] = step.terminated || step.truncated ? 1 : 0;
    pendingState_[i].resize(0);
}

std::optional<std::vector<double>> PpoAgent::learn() {
    ++counters_.envSteps;
    for (const Rollout& r : rollouts_)
        if (r.size < settings_.rolloutSteps)
            return std::nullopt;
    return update();
}

const std::vector<std::string>& PpoAgent::diagnosticNames() const {
    static const std::vector<std::string> n{"policyLoss",   "valueLoss",     "entropy",      "approxKl",
                                            "clipFraction", "actorGradNorm", "valueGradNorm"};
    return n;
}

RowVectorX<Real> PpoAgent::valuesOfStored(const MatrixX<Real>& stored) const {
    Mlp<Real>::Workspace ws;
    if (stateShift_.size() == 0)
        return value_.forward(stored, ws);
    const MatrixX<Real> inputs = (stored.colwise() - stateShift_).array().colwise() * stateScale_.array();
    return value_.forward(inputs, ws);
}

std::vector<double> PpoAgent::update() {
    const PpoSettings& s = settings_;
    const int t = s.rolloutSteps;
    const Eigen::Index total = Eigen::Index(t) * Eigen::Index(rollouts_.size());

    // 1. the batch, its values and log-probabilities under the networks that acted
    MatrixX<Real> states(stateSize(), total), preSquash(actionSize(), total);
    for (std::size_t i = 0; i < rollouts_.size(); ++i) {
        states.middleCols(Eigen::Index(i) * t, t) = rollouts_[i].states;
        preSquash.middleCols(Eigen::Index(i) * t, t) = rollouts_[i].preSquash;
    }
    Mlp<Real>::Workspace valueWs;
    const RowVectorX<Real> oldValues = value_.forward(states, valueWs);
    GaussianActor<Real>::Workspace actorWs;
    actor_.likelihood(states, preSquash, actorWs);
    const RowVectorX<Real> oldLogProb = actorWs.logProb();

    // 2. GAE per stream, then normalised over the batch
    RowVectorX<Real> advantages(total), returns(total);
    for (std::size_t i = 0; i < rollouts_.size(); ++i) {
        const Rollout& r = rollouts_[i];
        const Eigen::Index first = Eigen::Index(i) * t;
        const RowVectorX<Real> nextValues = valuesOfStored(r.nextStates);
        std::vector<GaeStep> steps(static_cast<std::size_t>(t));
        for (int k = 0; k < t; ++k) {
            const auto sk = static_cast<std::size_t>(k);
            const bool followed = k + 1 < t && !r.ended[sk]; // s'_k is the state acted on next
            steps[sk] = {r.rewards[k], double(oldValues[first + k]),
                         double(followed ? oldValues[first + k + 1] : nextValues[k]), r.terminated[sk] != 0,
                         r.ended[sk] != 0};
        }
        const std::vector<double> a = generalisedAdvantages(steps, s.gamma, s.lambda);
        for (int k = 0; k < t; ++k) {
            advantages[first + k] = static_cast<Real>(a[static_cast<std::size_t>(k)]);
            returns[first + k] =
                static_cast<Real>(a[static_cast<std::size_t>(k)] + steps[static_cast<std::size_t>(k)].value);
        }
    }
    const double mean = double(advantages.mean());
    const double spread = std::sqrt(double((advantages.array() - Real(mean)).square().mean()));
    advantages = ((advantages.array() - Real(mean)) / Real(spread + 1e-8)).matrix();

    // 3. epochs of shuffled minibatches
    std::vector<Eigen::Index> order(static_cast<std::size_t>(total));
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::vector<double> sums(diagnosticNames().size(), 0.0);
    VectorX<Real> gradient;
    MatrixX<Real> mbStates, mbPreSquash;
    RowVectorX<Real> mbOldLogProb, mbAdvantages, mbReturns, mbOldValues;
    int steps = 0;
    for (int epoch = 0; epoch < s.epochs; ++epoch) {
        for (std::size_t k = order.size() - 1; k > 0; --k) // Fisher-Yates
            std::swap(order[k], order[rng_.uniformIndex(k + 1)]);
        for (int m = 0; m < s.minibatches; ++m) {
            const Eigen::Index begin = total * m / s.minibatches, end = total * (m + 1) / s.minibatches;
            const Eigen::Index b = end - begin;
            mbStates.resize(stateSize(), b);
            mbPreSquash.resize(actionSize(), b);
            for (RowVectorX<Real>* row : {&mbOldLogProb, &mbAdvantages, &mbReturns, &mbOldValues})
                row->resize(b);
            for (Eigen::Index j = 0; j < b; ++j) {
                const Eigen::Index c = order[static_cast<std::size_t>(begin + j)];
                mbStates.col(j) = states.col(c);
                mbPreSquash.col(j) = preSquash.col(c);
                mbOldLogProb[j] = oldLogProb[c];
                mbAdvantages[j] = advantages[c];
                mbReturns[j] = returns[c];
                mbOldValues[j] = oldValues[c];
            }
            const PpoPolicyLoss policy =
                ppoPolicyLoss<Real>(actor_, mbStates, mbPreSquash, mbOldLogProb, mbAdvantages, s.clipRatio,
                                    s.entropyCoefficient, actorWs, &gradient);
            const double actorNorm = clipNorm(gradient, s.maxGradNorm);
            actorOptimiser_.step(actor_.network().parameters(), gradient);
            const double valueLoss =
                ppoValueLoss<Real>(value_, mbStates, mbReturns, mbOldValues, s.valueClip, valueWs, &gradient);
            const double valueNorm = clipNorm(gradient, s.maxGradNorm);
            valueOptimiser_.step(value_.parameters(), gradient);
            const double values[] = {policy.loss,         valueLoss, policy.entropy, policy.approxKl,
                                     policy.clipFraction, actorNorm, valueNorm};
            for (std::size_t q = 0; q < sums.size(); ++q)
                sums[q] += values[q];
            ++steps;
            ++counters_.updates;
        }
    }
    for (double& v : sums)
        v /= steps;
    for (std::size_t q = 0; q < sums.size(); ++q)
        if (!std::isfinite(sums[q]))
            throw DivergenceError(
                fmt::format("PPO update after {} environment steps: {} = {}; the networks are no "
                            "longer finite (check rewards and states, or lower the learning rates)",
                            counters_.envSteps, diagnosticNames()[q], sums[q]));
    for (Rollout& r : rollouts_)
        r.size = 0;
    return sums;
}

void PpoAgent::setActor(const GaussianActor<Real>& actor) {
    replaceActor(actor_, actor);
}

void PpoAgent::write(BinaryWriter& out) const {
    out.beginSection("ppoSizes");
    out.write<std::int32_t>(stateSize());
    out.write<std::int32_t>(actionSize());
    out.write<std::int32_t>(static_cast<std::int32_t>(rollouts_.size()));
    out.write<std::int32_t>(settings_.rolloutSteps);
    out.endSection();

    out.beginSection("ppoNetworks");
    actor_.network().write(out);
    value_.write(out);
    out.endSection();

    out.beginSection("ppoOptimisers");
    actorOptimiser_.write(out);
    valueOptimiser_.write(out);
    out.endSection();

    out.beginSection("ppoRollouts");
    for (const Rollout& r : rollouts_) {
        out.write<std::int32_t>(r.size);
        forEachArray(r, [&](const auto* data, Eigen::Index rows) { out.writeArray(data, rows, r.size); });
    }
    out.endSection();

    out.beginSection("ppoCounters");
    writeRandomStateAndCounters(out, rng_);
    out.endSection();
}

void PpoAgent::read(BinaryReader& in) {
    in.enterSection("ppoSizes");
    const auto states = in.read<std::int32_t>();
    const auto actions = in.read<std::int32_t>();
    const auto streams = in.read<std::int32_t>();
    const auto rolloutSteps = in.read<std::int32_t>();
    if (states != stateSize() || actions != actionSize() || rolloutSteps != settings_.rolloutSteps)
        in.fail(fmt::format(
            "written by an agent with state size {}, action size {} and rollouts of {} steps; this "
            "agent has state size {}, action size {} and rollouts of {} steps",
            states, actions, rolloutSteps, stateSize(), actionSize(), settings_.rolloutSteps));
    if (streams < 1 || streams > 1 << 16)
        in.fail(fmt::format("{} streams", streams));
    in.leaveSection();

    in.enterSection("ppoNetworks");
    actor_.network().read(in);
    value_.read(in);
    in.leaveSection();

    in.enterSection("ppoOptimisers");
    actorOptimiser_.read(in);
    valueOptimiser_.read(in);
    in.leaveSection();

    in.enterSection("ppoRollouts");
    rollouts_.assign(static_cast<std::size_t>(streams), emptyRollout());
    pendingState_.assign(static_cast<std::size_t>(streams), VectorX<Real>());
    pendingPreSquash_.assign(static_cast<std::size_t>(streams), VectorX<Real>());
    for (Rollout& r : rollouts_) {
        r.size = in.read<std::int32_t>();
        if (r.size < 0 || r.size > settings_.rolloutSteps)
            in.fail(fmt::format("a rollout of {} steps (at most {})", r.size, settings_.rolloutSteps));
        forEachArray(r, [&](auto* data, Eigen::Index rows) { in.readArray(data, rows, r.size); });
    }
    in.leaveSection();

    in.enterSection("ppoCounters");
    readRandomStateAndCounters(in, rng_);
    in.leaveSection();
}

} // namespace dfdrl::rl
