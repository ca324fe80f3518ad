#include "control/Actuators.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/ranges.h>

#include "io/Time.hpp"

namespace dfdrl {

namespace {

/// One actuator's keys: in a list its name, signal and maxAmplitude are required (the units of the
/// amplitude are those of the conditions it drives); the `actuation` form keeps its defaults.
ActuatorSettings readActuator(const Dictionary& d, bool listed) {
    ActuatorSettings s;
    if (listed) {
        s.name = d.get<std::string>("name");
        s.signal = d.get<std::string>("signal");
        s.maxAmplitude = d.getInRange("maxAmplitude", 0.0, 1e300);
    } else {
        s.signal = d.getOr<std::string>("signal", s.signal);
        s.name = s.signal;
        s.maxAmplitude = d.getInRangeOr("maxAmplitude", s.maxAmplitude, 0.0, 1e300);
    }
    s.smoothing = d.getInRangeOr("smoothing", s.smoothing, 1e-12, 1.0);
    s.signalLocation = d.location(d.has("signal") ? "signal" : "");
    return s;
}

void readInterval(const Dictionary& d, ActuationSettings& s) {
    s.actionInterval = d.getInRangeOr("actionInterval", s.actionInterval, 1e-300, 1e300);
    s.intervalLocation = d.location(d.has("actionInterval") ? "actionInterval" : "");
}

} // namespace

ActuationSettings ActuationSettings::read(const Dictionary& d) {
    ActuationSettings s;
    if (d.has("actuation") && d.has("actuators"))
        throw d.error("actuators",
                      "give either `actuation` (one actuator) or `actuators` (a list), not both");
    if (d.has("actuation")) {
        if (d.has("actionInterval"))
            throw d.error("actionInterval",
                          "with `actuation` the interval is actuation.actionInterval; a top-level "
                          "actionInterval goes with an `actuators` list");
        const Dictionary actuation = d.subDict("actuation");
        s.actuators = {readActuator(actuation, false)};
        readInterval(actuation, s);
        return s;
    }
    if (!d.has("actuators")) {
        if (d.has("actionInterval"))
            throw d.error("actionInterval",
                          "a top-level actionInterval goes with an `actuators` list; for the "
                          "default jets it is actuation.actionInterval");
        s.actuators.front().signalLocation = s.intervalLocation = d.location();
        return s;
    }
    const std::vector<Dictionary> entries = d.dictList("actuators");
    if (entries.empty())
        throw d.error("actuators", "the list is empty: an action needs at least one actuator");
    s.actuators.clear();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const ActuatorSettings a = readActuator(entries[i], true);
        for (std::size_t j = 0; j < i; ++j) {
            const ActuatorSettings& b = s.actuators[j];
            if (a.name == b.name)
                throw entries[i].error("name",
                                       fmt::format("actuator {} is named '{}' too (line {}): names must be "
                                                   "unique",
                                                   j + 1, a.name, entries[j].location("name").line));
            if (a.signal == b.signal)
                throw entries[i].error(
                    "signal", fmt::format("actuator '{}' drives the signal '{}' already (line {}): one "
                                          "actuator per signal",
                                          b.name, a.signal, b.signalLocation.line));
        }
        s.actuators.push_back(a);
    }
    readInterval(d, s);
    return s;
}

void ActuationSettings::ignore(const Dictionary& d) {
    for (const char* key : {"actuation", "actuators", "actionInterval"})
        d.ignore(key);
}

int ActuationSettings::stepsPerAction(double deltaT) const {
    return wholeTimeSteps(actionInterval, deltaT, "actionInterval", intervalLocation);
}

Eigen::VectorXd ActuationSettings::maxAmplitudes() const {
    Eigen::VectorXd m(actionSize());
    for (int k = 0; k < actionSize(); ++k)
        m[k] = actuators[k].maxAmplitude;
    return m;
}

Actuator::Actuator(VolField& U, const ActuatorSettings& settings) : settings_(settings) {
    const PolyMesh& mesh = U.mesh();
    std::vector<std::string> signals; // of every controlled condition, for the error
    for (Label p = 0; p < static_cast<Label>(mesh.patches().size()); ++p) {
        BoundaryCondition* bc = U.condition(p);
        auto* c = dynamic_cast<ControlledCondition*>(bc);
        if (!c)
            continue;
        const std::string& patch = mesh.patches()[p].name;
        signals.push_back(fmt::format("'{}' ({} {})", c->signalName(), bc->type(), patch));
        if (c->signalName() != settings_.signal)
            continue;
        if (!controlled_.empty() && bc->type() != type_)
            throw InputError(settings_.signalLocation,
                             fmt::format("conditions of two types follow the signal '{}' ({} {}, {} {}): an "
                                         "actuator drives conditions of one type, whose control has one unit",
                                         settings_.signal, type_, patches_.front(), bc->type(), patch));
        type_ = bc->type();
        controlled_.push_back(c);
        patches_.push_back(patch);
    }
    if (controlled_.empty())
        throw InputError(
            settings_.signalLocation,
            fmt::format("no controlled condition of U follows the signal '{}' ({})", settings_.signal,
                        signals.empty() ? std::string("U has none: syntheticJet, rotatingWallVelocity")
                                        : fmt::format("U's follow {}", fmt::join(signals, ", "))));
    amplitude_ = action_ = controlled_.front()->control();
}

void Actuator::setAction(double action) {
    action_ = std::clamp(action, -settings_.maxAmplitude, settings_.maxAmplitude);
}

void Actuator::advance() {
    amplitude_ += settings_.smoothing * (action_ - amplitude_);
    apply();
}

void Actuator::reset(double amplitude) {
    amplitude_ = action_ = amplitude;
    apply();
}

void Actuator::apply() {
    for (ControlledCondition* c : controlled_)
        c->setControl(amplitude_);
}

ControlReport Actuator::report(double referenceVelocity, double referenceLength) const {
    return controlled_.front()->report(referenceVelocity, referenceLength);
}

Actuators::Actuators(IncompressibleFlow& flow, const ActuationSettings& settings) : flow_(flow) {
    for (const ActuatorSettings& s : settings.actuators) {
        actuators_.emplace_back(flow.U(), s);
        for (const std::string& name : actuators_.back().patches())
            patchIds_.push_back(flow.mesh().findPatch(name));
    }
}

void Actuators::setAction(const Eigen::Ref<const Eigen::VectorXd>& action) {
    DFDRL_ASSERT(action.size() == size());
    for (int k = 0; k < size(); ++k)
        actuators_[k].setAction(action[k]);
}

Eigen::VectorXd Actuators::action() const {
    Eigen::VectorXd a(size());
    for (int k = 0; k < size(); ++k)
        a[k] = actuators_[k].action();
    return a;
}

void Actuators::advance() {
    for (Actuator& a : actuators_)
        a.advance();
    flow_.boundaryConditionsChanged(patchIds_);
}

void Actuators::reset(const Eigen::Ref<const Eigen::VectorXd>& amplitudes) {
    DFDRL_ASSERT(amplitudes.size() == size());
    for (int k = 0; k < size(); ++k)
        actuators_[k].reset(amplitudes[k]);
    flow_.boundaryConditionsChanged(patchIds_);
}

Eigen::VectorXd Actuators::amplitudes() const {
    Eigen::VectorXd v(size());
    for (int k = 0; k < size(); ++k)
        v[k] = actuators_[k].amplitude();
    return v;
}

void Actuators::addInfo(std::map<std::string, double>& info, double referenceVelocity,
                        double referenceLength) const {
    for (const Actuator& a : actuators_) {
        // One actuator keeps the keys of the single-jet environment, which its users read.
        const std::string suffix = size() == 1 ? "" : "_" + a.settings().name;
        const ControlReport r = a.report(referenceVelocity, referenceLength);
        info[r.name + suffix] = r.value;
        info["amplitude" + suffix] = a.amplitude();
    }
}

std::vector<std::string> Actuators::describe() const {
    std::vector<std::string> lines;
    for (int k = 0; k < size(); ++k) {
        const Actuator& a = actuators_[k];
        const ActuatorSettings& s = a.settings();
        lines.push_back(
            fmt::format("actuator {}  : '{}', signal '{}' on {} {} ({}), |a| <= {:g}, smoothing {:g}", k,
                        s.name, s.signal, a.patches().size(), a.conditionType(), fmt::join(a.patches(), " "),
                        s.maxAmplitude, s.smoothing));
    }
    return lines;
}

} // namespace dfdrl
