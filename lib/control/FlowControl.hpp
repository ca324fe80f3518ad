#pragma once
// The actuators of a cylinderFoamDRL run and what drives them, set from constant/controlProperties:
//
//   actuation:  {...}     # control/Actuators.hpp: one actuator (signal, maxAmplitude, smoothing,
//                         # actionInterval), or
//   actuators:  [...]     # a list of them, with
//   actionInterval: ...   # one interval for all
//   controller: {...}     # control/ControlLaw.hpp: none | constant | sinusoid | policy
//   environment: {...}    # read by the RL applications only (drl/FlowControlEnvironment.hpp)
//
// Actions start at the multiples of actionInterval counted from t = 0, so a restarted run
// asks the law for the same actions at the same times and continues bit for bit.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/Actuators.hpp"
#include "control/ControlLaw.hpp"
#include "run/FlowCase.hpp"

namespace dfdrl {

class FlowControl {
public:
    /// The control of `flowCase` from its constant/controlProperties; nullptr if the file does
    /// not exist or the controller is `none`.  Errors name file:line:key.
    static std::unique_ptr<FlowControl> read(FlowCase& flowCase);

    FlowControl(FlowCase& flowCase, const ActuationSettings& actuation, std::unique_ptr<ControlLaw> law);

    /// Before each time step: a new action at the start of an action period, then one
    /// smoothing step of the actuators.
    void beforeStep();

    const Actuators& actuators() const { return actuators_; }
    int stepsPerAction() const { return stepsPerAction_; }
    std::vector<std::string> describe() const;

private:
    /// The law's action for the period starting at step `timeIndex`.
    Eigen::VectorXd lawAction(long timeIndex);

    FlowCase& case_;
    Actuators actuators_;
    int stepsPerAction_;
    std::unique_ptr<ControlLaw> law_;
};

} // namespace dfdrl
