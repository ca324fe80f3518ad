#pragma once
// What sets the actuators' action in a run of cylinderFoamDRL, chosen by name in the `controller`
// entry of constant/controlProperties:
//
//   controller:
//     type: none          # uncontrolled: the actuators keep the values of their 0/U entries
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
//     type: policy        # a trained agent (dfTrain): its deterministic action tanh(μ(S)) on
//     file: training/policy   # the state lifted from the sensors of constant/sensorProperties
//
// The action has a component per actuator (control/Actuators.hpp).  Each number of `constant` and
// `sinusoid` is either one value for every component or a list of one per component:
//
//     type: sinusoid      # the jets at 3 Hz, the rotating cylinder at 1.5 Hz a quarter period later
//     amplitude: [1.0, 10]
//     frequency: [3.0, 1.5]
//     phase: [0, 90]
//
// A law is asked for an action at the start of every action period (actionInterval) and the
// action is held for that period, smoothed at every step by the actuators — the path an agent's
// actions take, so open-loop runs and trainings actuate the flow the same way.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Registry.hpp"
#include "io/Dictionary.hpp"
#include "postProcessing/FunctionObject.hpp"

namespace dfdrl {

class ControlLaw {
public:
    virtual ~ControlLaw() = default;
    /// The action for the period starting now, one component per actuator in its units; a law that
    /// observes the flow reads it from `flow`.
    virtual Eigen::VectorXd action(const FlowView& flow) = 0;
    /// One line for the banner.
    virtual std::string describe() const = 0;
};

/// What a law may need besides its own settings.
struct ControlLawContext {
    std::filesystem::path caseDir;
    const PolyMesh& mesh;
    Eigen::VectorXd actionScale; // physical action = actionScale .* agent action; its size is the action's
};

using ControlLawRegistry = Registry<ControlLaw, const Dictionary&, const ControlLawContext&>;
/// The laws registered so far: constant and sinusoid, and those of the libraries loaded (`none` is the
/// absence of a law and is handled by the caller).
ControlLawRegistry& controlLaws();
/// Every law a case may name, loaded or not: controlLaws() and `policy`, which is the RL library's
/// (drl/PolicyLaw.hpp), so that a flow solver without control links no RL code.
std::vector<std::string> controlLawNames();
/// The law called `type` (`where`: its key), loading the library that provides it first if needed.
std::unique_ptr<ControlLaw> createControlLaw(const std::string& type, const SourceLocation& where,
                                             const Dictionary& d, const ControlLawContext& context);

} // namespace dfdrl
