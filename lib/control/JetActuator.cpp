#include "control/JetActuator.hpp"

#include <algorithm>
#include <cmath>

namespace dfdrl {

ActuationSettings ActuationSettings::read(const Dictionary& d) {
    ActuationSettings s;
    s.signal = d.getOr<std::string>("signal", s.signal);
    s.maxAmplitude = d.getInRangeOr("maxAmplitude", s.maxAmplitude, 0.0, 1e300);
    s.smoothing = d.getInRangeOr("smoothing", s.smoothing, 1e-12, 1.0);
    s.actionInterval = d.getInRangeOr("actionInterval", s.actionInterval, 1e-300, 1e300);
    s.signalLocation = d.location(d.has("signal") ? "signal" : "");
    s.intervalLocation = d.location(d.has("actionInterval") ? "actionInterval" : "");
    return s;
}

int ActuationSettings::stepsPerAction(double deltaT) const {
    const double ratio = actionInterval / deltaT;
    const long steps = std::lround(ratio);
    if (steps < 1 || std::abs(ratio - steps) > 1e-6 * ratio)
        throw InputError(intervalLocation, fmt::format("actionInterval {:g} is not a whole number of time steps of {:g}",
                                            actionInterval, deltaT));
    return static_cast<int>(steps);
}

JetActuator::JetActuator(IncompressibleFlow& flow, const ActuationSettings& settings)
    : flow_(flow), settings_(settings) {
    for (ControlledCondition* c : controlledConditions(flow.U(), settings.signal))
        if (auto* jet = dynamic_cast<JetCondition*>(c)) {
            controlled_.push_back(jet);
            jets_.push_back(jet);
        }
    if (controlled_.empty())
        throw InputError(settings.signalLocation, fmt::format("no syntheticJet condition in U follows the signal '{}'",
                                            settings.signal));
    amplitude_ = action_ = controlled_.front()->control();
}

void JetActuator::setAction(double action) {
    action_ = std::clamp(action, -settings_.maxAmplitude, settings_.maxAmplitude);
}

void JetActuator::advance() {
    amplitude_ += settings_.smoothing * (action_ - amplitude_);
    apply();
}

void JetActuator::reset(double amplitude) {
    amplitude_ = action_ = amplitude;
    apply();
}

void JetActuator::apply() {
    for (JetCondition* jet : controlled_)
        jet->setControl(amplitude_);
    flow_.boundaryConditionsChanged();
}

double JetActuator::normalisedFlowRate(double meanVelocity, double diameter) const {
    return dfdrl::normalisedFlowRate(*jets_.front(), meanVelocity, diameter);
}

} // namespace dfdrl
