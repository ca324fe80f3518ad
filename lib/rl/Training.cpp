#include "rl/Training.hpp"

#include <exception>
#include <thread>

#include "core/Timer.hpp"

namespace dfdrl::rl {

namespace {
void checkSizes(const Environment& env, const StateLifter& lifter, int stateSize, int actionSize) {
    if (lifter.nSensors() != env.observationSize() || lifter.nActions() != env.actionSize() ||
        lifter.stateSize() != stateSize || env.actionSize() != actionSize)
        throw InputError(
            fmt::format("training setup does not fit together: environment with {} observations and "
                        "{} actions, lifter with {}, agent with state size {} and {} actions",
                        env.observationSize(), env.actionSize(), lifter.describe(), stateSize, actionSize));
}
/// steps[i] = envs[i]->step(actions[i]), the environments in threads of their own (the first on this one).
void stepSideBySide(const std::vector<Environment*>& envs, const std::vector<Eigen::VectorXd>& actions,
                    std::vector<StepResult>& steps) {
    std::vector<std::exception_ptr> errors(envs.size());
    const auto stepOne = [&](std::size_t i) {
        try {
            steps[i] = envs[i]->step(actions[i]);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < envs.size(); ++i)
        threads.emplace_back(stepOne, i);
    stepOne(0);
    for (std::thread& t : threads)
        t.join();
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);
}

} // namespace

void EpisodeSummary::addStep(const StepResult& step) {
    episodeReturn += step.reward;
    ++length;
    for (const auto& [key, value] : step.info)
        infoMeans[key] += value;
}

void EpisodeSummary::finish() {
    for (auto& [key, value] : infoMeans)
        value /= length;
    for (double& value : updateMeans)
        value /= double(updates);
}

void EpisodeSummary::addUpdate(const std::vector<double>& values) {
    if (updateMeans.empty())
        updateMeans.assign(values.size(), 0.0);
    for (std::size_t k = 0; k < values.size(); ++k)
        updateMeans[k] += values[k];
    ++updates;
}

void train(Agent& agent, const std::vector<Environment*>& envs, StateLifter& lifter,
           const TrainSettings& settings, const EpisodeCallback& onEpisode) {
    if (envs.empty())
        throw InputError("training needs at least one environment");
    for (const Environment* env : envs)
        checkSizes(*env, lifter, agent.stateSize(), agent.actionSize());
    const std::size_t n = envs.size();
    lifter.setStreams(static_cast<int>(n));
    agent.setStreams(static_cast<int>(n));
    while (agent.counters().envSteps < settings.maxEnvSteps &&
           agent.counters().episodes < settings.maxEpisodes) {
        std::vector<EpisodeSummary> summaries(n);
        std::vector<Eigen::VectorXd> stored(n), actions(n); // stored: what the agent gets
        std::vector<StepResult> steps(n);
        for (std::size_t i = 0; i < n; ++i) {
            summaries[i].episode = agent.counters().episodes + static_cast<long>(i);
            summaries[i].environment = static_cast<int>(i);
            lifter.reset(envs[i]->reset(deriveSeed(settings.seed, std::uint64_t(summaries[i].episode))),
                         static_cast<int>(i));
            stored[i] = lifter.storedState(static_cast<int>(i));
        }
        bool over = false;
        double environmentSeconds = 0.0;
        const double roundStart = wallTime();
        while (!over) {
            // The states with the statistics of now, as the minibatches of the next updates will have them.
            for (std::size_t i = 0; i < n; ++i)
                actions[i] = agent.explore(lifter.state(static_cast<int>(i)), static_cast<int>(i));
            const double stepStart = wallTime();
            stepSideBySide(envs, actions, steps);
            environmentSeconds += wallTime() - stepStart;
            over = true;
            for (std::size_t i = 0; i < n; ++i) {
                const StepResult& step = steps[i];
                lifter.push(step.observation, actions[i], static_cast<int>(i));
                const Eigen::VectorXd next = lifter.storedState(static_cast<int>(i));
                agent.observe({stored[i], actions[i], step.reward, next, step.terminated, step.truncated},
                              static_cast<int>(i));
                agent.setStateTransform(lifter.transform());
                if (const std::optional<std::vector<double>> diagnostics = agent.learn())
                    summaries[i].addUpdate(*diagnostics);
                summaries[i].addStep(step);
                stored[i] = next;
                const bool ended = step.terminated || step.truncated;
                if (i > 0 && ended != over)
                    throw Error(
                        "training: environments side by side must end their episodes at the same step");
                over = ended;
            }
        }
        const double roundSeconds = wallTime() - roundStart;
        for (EpisodeSummary& summary : summaries) {
            summary.environmentSeconds = environmentSeconds;
            summary.agentSeconds = roundSeconds - environmentSeconds;
            agent.countEpisode();
            summary.envSteps = agent.counters().envSteps;
            summary.finish();
            if (onEpisode)
                onEpisode(summary);
        }
    }
}

void train(Agent& agent, Environment& env, StateLifter& lifter, const TrainSettings& settings,
           const EpisodeCallback& onEpisode) {
    train(agent, std::vector<Environment*>{&env}, lifter, settings, onEpisode);
}

std::vector<EpisodeSummary> evaluateEpisodes(const GaussianActor<Real>& actor, Environment& env,
                                             const StateLifter& lifter, int nEpisodes, std::uint64_t seed) {
    checkSizes(env, lifter, actor.stateSize(), actor.actionSize());
    StateLifter frozen = lifter;
    frozen.setFrozen(true);
    frozen.setStreams(1);
    std::vector<EpisodeSummary> episodes;
    for (int k = 0; k < nEpisodes; ++k) {
        EpisodeSummary e;
        e.episode = k;
        Eigen::VectorXd state = frozen.reset(env.reset(deriveSeed(seed, std::uint64_t(k))));
        for (bool over = false; !over;) {
            const Eigen::VectorXd action = actor.deterministic(state.cast<Real>()).col(0).cast<double>();
            const StepResult step = env.step(action);
            state = frozen.push(step.observation, action);
            e.addStep(step);
            over = step.terminated || step.truncated;
        }
        e.finish();
        episodes.push_back(std::move(e));
    }
    return episodes;
}

std::vector<double> evaluate(const GaussianActor<Real>& actor, Environment& env, const StateLifter& lifter,
                             int nEpisodes, std::uint64_t seed) {
    std::vector<double> returns;
    for (const EpisodeSummary& e : evaluateEpisodes(actor, env, lifter, nEpisodes, seed))
        returns.push_back(e.episodeReturn);
    return returns;
}

} // namespace dfdrl::rl
