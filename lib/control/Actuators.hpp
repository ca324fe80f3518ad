#pragma once
// The actuators as a controller drives them (paper §2.1 eq. 2.3, §3.2): a list of named actuators,
// actuator k taking component k of a vector action.
//
// Actuator k follows one control signal: every controlled condition of U with that signal name
// (fields/ControlledCondition.hpp: the syntheticJet pair jet1/jet2, a rotatingWallVelocity wall)
// takes its value V_k.  An action a is held for one action period (actionInterval of simulated
// time, one for all actuators: the agent acts on one clock).  Within it every V_k relaxes towards
// a_k at every numerical time step,
//
//     V_k ← V_k + α_k (a_k − V_k),        α_k = smoothing (0.1),
//
// so that the boundary values, and with them the forces, never jump when the action changes (R19).
// a_k is clipped to [−maxAmplitude_k, maxAmplitude_k], in the units of the conditions' control: the
// jets' V_max at the arc centre [m/s] (jet1, sign +1, blows for V > 0 while jet2 sucks the same flow
// rate; finiteVolume/JetCondition.hpp), a rotating wall's ω [rad/s].
//
//   actuation:                 (constant/controlProperties: one actuator, the paper's jets)
//     signal: jet              # (default jet)
//     maxAmplitude: 1.5        # [m/s]; Q* = 0.0582 · V for the paper's parabolic jets (default 1.5)
//     smoothing: 0.1           # α in (0, 1]; 1 switches at once (default 0.1)
//     actionInterval: 0.025    # simulated time per action: 50 steps at deltaT 5e-4 (default 0.025)
//
//   actuators:                 (instead: any number, in the order of the action's components)
//     - name: jets             # names the actuator in messages and info keys (required, unique)
//       signal: jet            # the conditions it drives (required; one actuator per signal)
//       maxAmplitude: 1.5      # (required: its units are those of the conditions' control)
//       smoothing: 0.1         # (default 0.1)
//     - name: rotation
//       signal: cylinder       # a rotatingWallVelocity patch's signal (default: its patch name)
//       maxAmplitude: 20       # [rad/s]: surface speed ωD/2 = 1 = Ū at D = 0.1
//   actionInterval: 0.025      # (default 0.025)
//
// The `actuation` form is a list of one actuator named after its signal.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fields/ControlledCondition.hpp"
#include "io/Dictionary.hpp"
#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl {

struct ActuatorSettings {
    std::string name = "jet";
    std::string signal = "jet";
    double maxAmplitude = 1.5;
    double smoothing = 0.1;
    SourceLocation signalLocation; // where the signal was read, for the error when nothing follows it
};

struct ActuationSettings {
    std::vector<ActuatorSettings> actuators{ActuatorSettings{}}; // default: the paper's jets
    double actionInterval = 0.025;
    SourceLocation intervalLocation; // where it was read, for errors

    /// Reads `actuation` (one actuator) or `actuators` and `actionInterval` (a list) from the top level of
    /// constant/controlProperties; neither: the defaults.  An empty list, an unknown key, a name or a signal
    /// given twice, both forms at once are InputErrors naming file:line:key.
    static ActuationSettings read(const Dictionary& controlProperties);
    /// Marks the keys `read` reads as read without reading them (an uncontrolled run keeps them for the
    /// next).
    static void ignore(const Dictionary& controlProperties);

    /// Time steps per action: actionInterval / deltaT, which must be a whole number ≥ 1 (an
    /// InputError at intervalLocation otherwise).
    int stepsPerAction(double deltaT) const;
    /// Components of the action: one per actuator.
    int actionSize() const { return static_cast<int>(actuators.size()); }
    /// maxAmplitude per component: an agent's action in [−1, 1] times these is the physical action.
    Eigen::VectorXd maxAmplitudes() const;
};

/// One actuator: the controlled conditions of U following one signal.
class Actuator {
public:
    /// An InputError at settings.signalLocation if no condition of U follows the signal, or if
    /// conditions of different types do (their controls would be in different units).
    Actuator(VolField& U, const ActuatorSettings& settings);

    /// The target of the current action, clipped to ±maxAmplitude.
    void setAction(double action);
    double action() const { return action_; }
    /// One smoothing step, set on the conditions (IncompressibleFlow::boundaryConditionsChanged follows).
    void advance();
    /// Sets amplitude and target at once (the start of an episode).
    void reset(double amplitude);
    double amplitude() const { return amplitude_; }

    const ActuatorSettings& settings() const { return settings_; }
    /// The patches of the conditions it drives (patch order), and their condition type.
    const std::vector<std::string>& patches() const { return patches_; }
    const std::string& conditionType() const { return type_; }
    /// What its first condition reports (fields/ControlledCondition.hpp): for the jets jet1's Q*
    /// (jet2 carries the opposite flow rate).
    ControlReport report(double referenceVelocity, double referenceLength) const;

private:
    void apply();

    ActuatorSettings settings_;
    std::vector<ControlledCondition*> controlled_;
    std::vector<std::string> patches_;
    std::string type_;
    double action_ = 0.0;
    double amplitude_ = 0.0;
};

/// The actuators of a flow, in the order of the action's components.
class Actuators {
public:
    /// Starts at the conditions' current values (their 0/U or time-folder entries).
    Actuators(IncompressibleFlow& flow, const ActuationSettings& settings);

    int size() const { return static_cast<int>(actuators_.size()); }
    const Actuator& operator[](int k) const { return actuators_[k]; }

    /// Component k of `action` to actuator k (clipped there); size() components.
    void setAction(const Eigen::Ref<const Eigen::VectorXd>& action);
    Eigen::VectorXd action() const;
    /// One smoothing step of every actuator, then the flow's boundary values; call before each time step.
    void advance();
    /// Sets every actuator's amplitude and target at once (the start of an episode).
    void reset(const Eigen::Ref<const Eigen::VectorXd>& amplitudes);
    Eigen::VectorXd amplitudes() const;

    /// The RL environment's info entries of the actuators: each one's amplitude and report, keyed
    /// `amplitude` and e.g. `Qstar` for a single actuator (as before the list), `amplitude_<name>` and
    /// `Qstar_<name>` for several.
    void addInfo(std::map<std::string, double>& info, double referenceVelocity, double referenceLength) const;
    /// One line per actuator, for banners.
    std::vector<std::string> describe() const;

private:
    IncompressibleFlow& flow_;
    std::vector<Actuator> actuators_;
    std::vector<Label> patchIds_; // every actuator's patches: those whose values change
};

} // namespace dfdrl
