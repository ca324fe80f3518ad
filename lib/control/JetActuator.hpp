#pragma once
// The synthetic jets as a controller drives them (paper §2.1 eq. 2.3, §3.2).
//
// An action a is held for one action period (actionInterval of simulated time).  Within it the
// jet amplitude V relaxes towards a at every numerical time step,
//
//     V ← V + α (a − V),        α = smoothing (0.1),
//
// so that the jet velocity, and with it the lift, never jumps when the action changes (R19).
// a is clipped to [−maxAmplitude, maxAmplitude].  V is the amplitude of every syntheticJet
// condition of U that follows `signal` (finiteVolume/JetCondition.hpp): the wall-normal
// velocity at the arc centre [m/s]; jet1 (sign +1) blows for V > 0 while jet2 (sign −1) sucks
// the same flow rate.
//
//   actuation:                 (constant/controlProperties)
//     signal: jet
//     maxAmplitude: 1.5        # [m/s]; Q* = 0.0582 · V for the paper's parabolic jets
//     smoothing: 0.1           # α in (0, 1]; 1 switches the jets at once
//     actionInterval: 0.025    # simulated time per action: 50 steps at deltaT 5e-4
#include <string>
#include <vector>

#include "finiteVolume/JetCondition.hpp"
#include "io/Dictionary.hpp"
#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl {

struct ActuationSettings {
    std::string signal = "jet";
    double maxAmplitude = 1.5;
    double smoothing = 0.1;
    double actionInterval = 0.025;
    SourceLocation signalLocation, intervalLocation; // where they were read, for errors

    /// Reads the `actuation` sub-dictionary (every key optional).
    static ActuationSettings read(const Dictionary& d);
    /// Time steps per action: actionInterval / deltaT, which must be a whole number ≥ 1 (an
    /// InputError at intervalLocation otherwise).
    int stepsPerAction(double deltaT) const;
};

class JetActuator {
public:
    /// The jets of `flow` following settings.signal; an InputError at signalLocation if there is none.
    JetActuator(IncompressibleFlow& flow, const ActuationSettings& settings);

    /// The target of the current action, clipped to ±maxAmplitude.
    void setAction(double action);
    double action() const { return action_; }
    /// One smoothing step, applied to the jets; call before each time step.
    void advance();
    /// Sets amplitude and target at once (the start of an episode).
    void reset(double amplitude);
    double amplitude() const { return amplitude_; }

    const std::vector<const JetCondition*>& jets() const { return jets_; }
    /// Q* = Q / (Ū D) of the first jet (jet1; the other carries the opposite flow rate).
    double normalisedFlowRate(double meanVelocity, double diameter) const;
    const ActuationSettings& settings() const { return settings_; }

private:
    void apply();

    IncompressibleFlow& flow_;
    ActuationSettings settings_;
    std::vector<JetCondition*> controlled_;
    std::vector<const JetCondition*> jets_;
    double action_ = 0.0;
    double amplitude_ = 0.0;
};

} // namespace dfdrl
