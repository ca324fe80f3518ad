#pragma once
// The jets of a cylinderFoamDRL run, set from constant/controlProperties:
//
//   actuation:  {...}     # control/JetActuator.hpp: signal, maxAmplitude, smoothing, actionInterval
//   controller: {...}     # control/ControlLaw.hpp: none | constant | sinusoid | policy
//   environment: {...}    # read by the RL applications only (control/FlowControlEnvironment.hpp)
//
// Actions start at the multiples of actionInterval counted from t = 0, so a restarted run
// asks the law for the same actions at the same times and continues bit for bit.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/ControlLaw.hpp"
#include "run/FlowCase.hpp"
#include "control/JetActuator.hpp"

namespace dfdrl {

class JetControl {
public:
    /// The control of `flowCase` from its constant/controlProperties; nullptr if the file does
    /// not exist or the controller is `none`.  Errors name file:line:key.
    static std::unique_ptr<JetControl> read(FlowCase& flowCase);

    JetControl(FlowCase& flowCase, const ActuationSettings& actuation, std::unique_ptr<ControlLaw> law);

    /// Before each time step: a new action at the start of an action period, then one
    /// smoothing step of the jets.
    void beforeStep();

    const JetActuator& actuator() const { return actuator_; }
    int stepsPerAction() const { return stepsPerAction_; }
    std::vector<std::string> describe() const;

private:
    /// The law's action for the period starting at step `timeIndex`.
    double lawAction(long timeIndex);

    FlowCase& case_;
    JetActuator actuator_;
    int stepsPerAction_;
    std::unique_ptr<ControlLaw> law_;
};

} // namespace dfdrl
