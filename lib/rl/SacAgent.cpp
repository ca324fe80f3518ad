#include "rl/SacAgent.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include <fmt/ranges.h>

namespace dfdrl::rl {

namespace {
SacNetworks<Real> makeNetworks(int stateSize, int actionSize, const SacSettings& s, Rng& rng) {
    s.validate();
    if (stateSize < 1 || actionSize < 1)
        throw InputError(fmt::format("SAC agent: state size ({}) and action size ({}) must be positive",
                                     stateSize, actionSize));
    return SacNetworks<Real>(stateSize, actionSize, s.actorHidden, s.criticHidden, rng);
}
} // namespace

void SacSettings::validate() const {
    const SettingCheck check("SAC");
    check.layers(actorHidden, "actorHidden");
    check.layers(criticHidden, "criticHidden");
    check(actorLearningRate > 0, "actorLearningRate", fmt::format("{}", actorLearningRate), "> 0");
    check(criticLearningRate > 0, "criticLearningRate", fmt::format("{}", criticLearningRate), "> 0");
    check(alphaLearningRate > 0, "alphaLearningRate", fmt::format("{}", alphaLearningRate), "> 0");
    check(gamma >= 0 && gamma <= 1, "gamma", fmt::format("{}", gamma), "[0, 1]");
    check(tau > 0 && tau <= 1, "tau", fmt::format("{}", tau), "(0, 1]");
    check(alpha > 0, "alpha", fmt::format("{}", alpha), "> 0");
    check(batchSize > 0, "batchSize", fmt::format("{}", batchSize), ">= 1");
    check(bufferSize > 0, "bufferSize", fmt::format("{}", bufferSize), ">= 1");
    check(warmupSteps >= 0, "warmupSteps", fmt::format("{}", warmupSteps), ">= 0");
    check(updatesPerStep >= 0, "updatesPerStep", fmt::format("{}", updatesPerStep), ">= 0");
    check(nStep >= 1, "nStep", fmt::format("{}", nStep), ">= 1");
    static_assert(WorkerPool::maxThreads == 1024, "the range below");
    check(!threads || (*threads >= 1 && *threads <= WorkerPool::maxThreads), "threads",
          fmt::format("{}", threads.value_or(0)), "[1, 1024]");
}

int SacSettings::updateThreads() const {
    const int cores = static_cast<int>(std::thread::hardware_concurrency()); // 0 when unknown
    return threads.value_or(std::clamp(cores, 1, WorkerPool::maxThreads));
}

SacAgent::SacAgent(int stateSize, int actionSize, const SacSettings& settings, std::uint64_t seed)
    : settings_(settings), rng_(seed), networks_(makeNetworks(stateSize, actionSize, settings, rng_)),
      criticOptimisers_{Adam<Real>(networks_.critic(0).nParameters(), {settings.criticLearningRate}),
                        Adam<Real>(networks_.critic(1).nParameters(), {settings.criticLearningRate})},
      actorOptimiser_(networks_.actor().network().nParameters(), {settings.actorLearningRate}),
      alphaOptimiser_(1, {settings.alphaLearningRate}),
      logAlpha_(VectorX<Real>::Constant(1, static_cast<Real>(std::log(settings.alpha)))),
      buffer_(stateSize, actionSize, settings.bufferSize),
      collectors_(1, NStepCollector(settings.nStep, settings.gamma)),
      workers_(std::make_unique<WorkerPool>(settings.updateThreads())) {
    networks_.setWorkers(workers_.get());
}

std::string SacAgent::describe() const {
    const SacSettings& s = settings_;
    return fmt::format(
        "actor {} critic {}, lr {:g}/{:g}, gamma {:g}, alpha {}{:g}, batch {}, buffer {}, warm-up {} "
        "steps, {} thread(s) per update",
        fmt::join(s.actorHidden, "x"), fmt::join(s.criticHidden, "x"), s.actorLearningRate,
        s.criticLearningRate, s.gamma, s.autoAlpha ? "auto from " : "", s.alpha, s.batchSize, s.bufferSize,
        s.warmupSteps, workers_->size());
}

void SacAgent::setStreams(int n) {
    collectors_.assign(static_cast<std::size_t>(n), NStepCollector(settings_.nStep, settings_.gamma));
}

void SacAgent::observe(const Experience& step, int stream) {
    for (const Transition& t :
         collectors_.at(static_cast<std::size_t>(stream))
             .push(step.state, step.action, step.reward, step.nextState, step.terminated, step.truncated))
        buffer_.add(t);
}

std::optional<std::vector<double>> SacAgent::learn() {
    if (const std::optional<UpdateStats> stats = onEnvStep())
        return stats->values();
    return std::nullopt;
}

const std::vector<std::string>& UpdateStats::names() {
    static const std::vector<std::string> n{"criticLoss1",     "criticLoss2",     "actorLoss",
                                            "meanQ",           "alpha",           "entropy",
                                            "criticGradNorm1", "criticGradNorm2", "actorGradNorm"};
    return n;
}

std::vector<double> UpdateStats::values() const {
    return {criticLoss[0],         criticLoss[1],         actorLoss,        meanQ, alpha, entropy,
            criticGradientNorm[0], criticGradientNorm[1], actorGradientNorm};
}

void SacAgent::setStateTransform(const StateTransform& t) {
    if (!t.identity() && (t.shift.size() != stateSize() || t.scale.size() != stateSize()))
        throw Error(fmt::format("SAC agent: a state transform of size {} for states of size {}",
                                t.shift.size(), stateSize()));
    stateShift_ = t.shift.cast<Real>();
    stateScale_ = t.scale.cast<Real>();
}

double SacAgent::alpha() const {
    return std::exp(double(logAlpha_[0]));
}

Eigen::VectorXd SacAgent::explore(const Eigen::Ref<const Eigen::VectorXd>& state, int /*stream*/) {
    if (counters_.envSteps < settings_.warmupSteps) {
        Eigen::VectorXd a(actionSize());
        for (int k = 0; k < actionSize(); ++k)
            a[k] = rng_.uniform(-1.0, 1.0);
        return a;
    }
    MatrixX<Real> noise(actionSize(), 1);
    rng_.fillNormal(noise);
    GaussianActor<Real>::Workspace ws;
    networks_.actor().sample(state.cast<Real>(), noise, ws);
    return ws.action().col(0).cast<double>();
}

std::optional<UpdateStats> SacAgent::onEnvStep() {
    ++counters_.envSteps;
    std::optional<UpdateStats> stats;
    if (counters_.envSteps >= settings_.warmupSteps && buffer_.size() >= settings_.batchSize)
        for (int k = 0; k < settings_.updatesPerStep; ++k)
            stats = update();
    return stats;
}

UpdateStats SacAgent::update() {
    const SacSettings& s = settings_;
    const Real alphaNow = static_cast<Real>(alpha());
    UpdateStats stats;

    // 1-2. minibatch (stored states -> inputs) and soft TD target
    buffer_.sample(s.batchSize, s.gamma, rng_, batch_);
    if (stateShift_.size() > 0)
        for (MatrixX<Real>* states : {&batch_.states, &batch_.nextStates})
            *states = (states->colwise() - stateShift_).array().colwise() * stateScale_.array();
    noise_.resize(actionSize(), s.batchSize);
    rng_.fillNormal(noise_);
    const RowVectorX<Real> y = networks_.tdTarget(batch_, noise_, alphaNow);

    // 3. critics
    for (int i = 0; i < 2; ++i) {
        stats.criticLoss[i] = networks_.criticLoss(i, batch_, y, &gradient_);
        stats.criticGradientNorm[i] = gradient_.norm();
        criticOptimisers_[i].step(networks_.critic(i).parameters(), gradient_);
    }

    // 4. actor, against the updated critics
    rng_.fillNormal(noise_);
    const SacNetworks<Real>::ActorLoss actor =
        networks_.actorLoss(batch_.states, noise_, alphaNow, &gradient_);
    stats.actorGradientNorm = gradient_.norm();
    actorOptimiser_.step(networks_.actor().network().parameters(), gradient_);
    stats.actorLoss = actor.loss;
    stats.entropy = -actor.meanLogProb;
    stats.meanQ = double(alphaNow) * actor.meanLogProb - actor.loss; // J_pi = mean(alpha log pi - min Q)

    // 5. temperature: dJ/dlog alpha = -(mean log pi + Hbar)
    if (s.autoAlpha) {
        const double targetEntropy = s.targetEntropy.value_or(-double(actionSize()));
        const VectorX<Real> g =
            VectorX<Real>::Constant(1, static_cast<Real>(-(actor.meanLogProb + targetEntropy)));
        alphaOptimiser_.step(logAlpha_, g);
    }
    stats.alpha = alpha();

    // 6. target critics
    networks_.updateTargets(s.tau);
    ++counters_.updates;
    // A NaN spreads through every parameter within an update or two: stop at the first one, by name.
    const std::vector<double> values = stats.values();
    for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k]))
            throw DivergenceError(fmt::format("SAC update {} (after {} environment steps): {} = {}; the "
                                              "networks are no longer finite (check rewards and states, or "
                                              "lower the learning rates)",
                                              counters_.updates, counters_.envSteps, UpdateStats::names()[k],
                                              values[k]));
    return stats;
}

void SacAgent::setActor(const GaussianActor<Real>& actor) {
    replaceActor(networks_.actor(), actor);
}

void SacAgent::write(BinaryWriter& out) const {
    out.beginSection("sacSizes");
    out.write<std::int32_t>(stateSize());
    out.write<std::int32_t>(actionSize());
    out.endSection();

    out.beginSection("sacNetworks");
    networks_.write(out);
    out.endSection();

    out.beginSection("sacOptimisers");
    for (const Adam<Real>& adam : criticOptimisers_)
        adam.write(out);
    actorOptimiser_.write(out);
    alphaOptimiser_.write(out);
    out.writeMatrix(logAlpha_);
    out.endSection();

    out.beginSection("replayBuffer");
    buffer_.write(out);
    out.endSection();

    out.beginSection("sacCounters");
    writeRandomStateAndCounters(out, rng_);
    out.endSection();
}

void SacAgent::read(BinaryReader& in) {
    in.enterSection("sacSizes");
    const auto states = in.read<std::int32_t>();
    const auto actions = in.read<std::int32_t>();
    if (states != stateSize() || actions != actionSize())
        in.fail(fmt::format(
            "written by an agent with state size {} and action size {}; this agent has state size "
            "{} and action size {}",
            states, actions, stateSize(), actionSize()));
    in.leaveSection();

    in.enterSection("sacNetworks");
    networks_.read(in);
    in.leaveSection();

    in.enterSection("sacOptimisers");
    for (Adam<Real>& adam : criticOptimisers_)
        adam.read(in);
    actorOptimiser_.read(in);
    alphaOptimiser_.read(in);
    in.readMatrix(logAlpha_, 1, 1);
    in.leaveSection();

    in.enterSection("replayBuffer");
    buffer_.read(in);
    in.leaveSection();

    in.enterSection("sacCounters");
    readRandomStateAndCounters(in, rng_);
    in.leaveSection();
}

} // namespace dfdrl::rl
