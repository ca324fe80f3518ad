#pragma once
// What sets the jets' action in a run of cylinderFoamDRL, chosen by name in the `controller`
// entry of constant/controlProperties:
//
//   controller:
//     type: none          # uncontrolled: the jets keep the amplitude of their 0/U entries
//
//     type: constant      # a = amplitude for the whole run
//     amplitude: 0.5
//
//     type: sinusoid      # open loop: a = offset + amplitude · sin(2π frequency t + phase)
//     amplitude: 1.0
//     frequency: 3.0      # [1/time]
//     phase: 0            # [deg]  (optional)
//     offset: 0           # (optional)
//
// A law is asked for an action at the start of every action period (actionInterval) and the
// action is held for that period, smoothed at every step by the JetActuator — the path an
// agent's actions take, so open-loop runs and trainings actuate the flow the same way.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/Registry.hpp"
#include "io/Dictionary.hpp"

namespace dfdrl {

class ControlLaw {
public:
    virtual ~ControlLaw() = default;
    /// The action for the period starting at `time`, given the sensor readings then.
    virtual double action(double time, const Eigen::VectorXd& observation) = 0;
    /// One line for the banner.
    virtual std::string describe() const = 0;
};

using ControlLawRegistry = Registry<ControlLaw, const Dictionary&>;
/// constant, sinusoid (`none` is the absence of a law and is handled by the caller).
ControlLawRegistry& controlLaws();

} // namespace dfdrl
