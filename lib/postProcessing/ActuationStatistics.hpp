#pragma once
// What the actuators did over a window of a force history: the columns after the forces
// (ForceCoeffs.hpp: Qstar_jet1 for a synthetic jet, omega_cylinder for a rotating wall), sampled
// once per action, at the end of each action period, where the smoothed actuation has reached (or
// approached) the action's target:
//     mean x̄ = ⟨x_k⟩, mean magnitude ⟨|x_k|⟩, rms sqrt(⟨x_k²⟩),
//     mean change between consecutive actions ⟨|x_k − x_{k−1}|⟩
// The last is issue 15's measure of how smooth a policy's actuation is: a policy that switches the
// jets between large opposite flow rates from one action to the next has ⟨|Δx|⟩ near 2⟨|x|⟩.
#include <string>
#include <vector>

#include "postProcessing/ForceHistory.hpp"

namespace dfdrl {

/// The action periods: the k-th ends at start + k · interval (k ≥ 1).
struct ActionSampling {
    double start = 0.0;
    double interval = 0.0;
};

struct ActuationStatistics {
    std::string column; // e.g. Qstar_jet1
    std::size_t actions = 0;
    double mean = 0, meanAbs = 0, rms = 0;
    double meanAbsChange = 0; // over actions − 1 consecutive pairs (0 for one action)
};

/// The columns of `history` that are not the forceCoeffs function's own (Cd, Cl and their parts).
std::vector<std::string> actuatorColumns(const ForceHistory& history);

/// The statistics of every actuator column over the action periods ending in [from, to].  InputError
/// (naming the file) if `sampling.interval` is not positive, if no period ends in the window, or if a
/// period's end has no row within a thousandth of the interval (a history not written every step).
std::vector<ActuationStatistics> actuationStatistics(const ForceHistory& history,
                                                     const ActionSampling& sampling, double from, double to);

} // namespace dfdrl
