#pragma once
// Train an agent for a number of steps, then score its deterministic policy: the learning tests of both
// agents.
#include <chrono>
#include <numeric>

#include <gtest/gtest.h>

#include "rl/Training.hpp"

namespace dfdrl::rl::test {

struct LearningRun {
    double meanReturn;
    double seconds;
};

/// Trains `agent` for `steps` environment steps, then returns the mean of 100 deterministic evaluation
/// episodes from start states the training never saw (with only 10 the mean moves by ±30 with the start
/// states drawn, e.g. −95 or −153 for the same SAC policy) and the training's wall time.
inline LearningRun trainAndScore(Agent& agent, Environment& env, StateLifter& lifter, long steps,
                                 std::uint64_t seed) {
    const auto t0 = std::chrono::steady_clock::now();
    train(agent, env, lifter, {.maxEnvSteps = steps, .seed = seed});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(agent.counters().envSteps, steps);
    const std::vector<double> returns = evaluate(agent.actor(), env, lifter, 100, 2024);
    return {std::accumulate(returns.begin(), returns.end(), 0.0) / double(returns.size()), seconds};
}

} // namespace dfdrl::rl::test
