#include "rl/StateLifter.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dfdrl::rl {

StateLifterSettings StateLifterSettings::vanilla() {
    StateLifterSettings s;
    s.history = 1;
    s.includeActions = false;
    return s;
}

StateLifter::StateLifter(int nSensors, int nActions, const StateLifterSettings& settings)
    : settings_(settings), nActions_(nActions), mean_(Eigen::VectorXd::Zero(std::max(nSensors, 0))),
      m2_(Eigen::VectorXd::Zero(std::max(nSensors, 0))) {
    if (settings.history < 1 || nSensors < 1 || nActions < 0)
        throw InputError(
            fmt::format("state lifter: history ({}) and sensors ({}) must be positive, actions ({}) "
                        "non-negative",
                        settings.history, nSensors, nActions));
    setStreams(1);
}

void StateLifter::setStreams(int n) {
    if (n < 1)
        throw InputError(fmt::format("state lifter: {} streams (at least one)", n));
    histories_.assign(n, History{Eigen::MatrixXd::Zero(settings_.history, nSensors()),
                                 Eigen::MatrixXd::Zero(settings_.history, nActions_), 0});
}

StateLifter::History& StateLifter::history(int stream) {
    return const_cast<History&>(std::as_const(*this).history(stream));
}

const StateLifter::History& StateLifter::history(int stream) const {
    if (stream < 0 || stream >= nStreams())
        throw Error(fmt::format("state lifter: stream {} of {}", stream, nStreams()));
    return histories_[stream];
}

void StateLifter::record(const Eigen::Ref<const Eigen::VectorXd>& observation) {
    if (observation.size() != nSensors())
        throw InputError(
            fmt::format("state lifter: an observation of {} values where {} sensors were expected",
                        observation.size(), nSensors()));
    if (frozen_)
        return;
    ++count_;
    const Eigen::VectorXd delta = observation - mean_;
    mean_ += delta / double(count_);
    m2_.array() += delta.array() * (observation - mean_).array();
}

Eigen::VectorXd StateLifter::reset(const Eigen::Ref<const Eigen::VectorXd>& firstObservation, int stream) {
    History& h = history(stream);
    record(firstObservation);
    h.sensors.rowwise() = firstObservation.transpose();
    h.actions.setZero();
    h.newest = settings_.history - 1;
    return state(stream);
}

Eigen::VectorXd StateLifter::push(const Eigen::Ref<const Eigen::VectorXd>& observation,
                                  const Eigen::Ref<const Eigen::VectorXd>& lastAction, int stream) {
    if (lastAction.size() != nActions_)
        throw InputError(fmt::format("state lifter: an action of {} values where {} were expected",
                                     lastAction.size(), nActions_));
    History& h = history(stream);
    record(observation);
    h.newest = (h.newest + 1) % settings_.history;
    h.sensors.row(h.newest) = observation.transpose();
    h.actions.row(h.newest) = lastAction.transpose();
    return state(stream);
}

Eigen::VectorXd StateLifter::standardDeviation() const {
    if (count_ < 2)
        return Eigen::VectorXd::Ones(nSensors());
    return (m2_ / double(count_ - 1)).cwiseSqrt();
}

Eigen::VectorXd StateLifter::state(int stream) const {
    const History& h = history(stream);
    const int m = settings_.history, i = nSensors(), cols = nColumns();
    Eigen::VectorXd invStd = Eigen::VectorXd::Ones(i);
    Eigen::VectorXd shift = Eigen::VectorXd::Zero(i);
    if (settings_.standardise) {
        shift = mean_;
        const Eigen::VectorXd sd = standardDeviation();
        for (int c = 0; c < i; ++c)
            invStd[c] = sd[c] > 1e-12 * (1.0 + std::abs(mean_[c])) ? 1.0 / sd[c] : 1.0;
    }
    Eigen::VectorXd s(stateSize());
    for (int r = 0; r < m; ++r) {
        const int slot = (h.newest + 1 + r) % m; // r = 0 the oldest
        for (int c = 0; c < i; ++c)
            s[r * cols + c] = settings_.sensorScale * (h.sensors(slot, c) - shift[c]) * invStd[c];
        if (settings_.includeActions)
            for (int c = 0; c < nActions_; ++c)
                s[r * cols + i + c] = settings_.actionScale * h.actions(slot, c);
    }
    return s;
}

void StateLifter::write(BinaryWriter& out) const {
    out.write<std::int32_t>(nSensors());
    out.write<std::int32_t>(nActions_);
    out.write<std::int32_t>(settings_.history);
    out.write(settings_.sensorScale);
    out.write(settings_.actionScale);
    out.write<std::uint8_t>(settings_.includeActions ? 1 : 0);
    out.write<std::uint8_t>(settings_.standardise ? 1 : 0);
    out.write<std::uint8_t>(frozen_ ? 1 : 0);
    out.write<std::int64_t>(count_);
    out.writeMatrix(mean_);
    out.writeMatrix(m2_);
}

StateLifter StateLifter::read(BinaryReader& in) {
    const auto sensors = in.read<std::int32_t>();
    const auto actions = in.read<std::int32_t>();
    StateLifterSettings settings;
    settings.history = in.read<std::int32_t>();
    settings.sensorScale = in.read<double>();
    settings.actionScale = in.read<double>();
    settings.includeActions = in.read<std::uint8_t>() != 0;
    settings.standardise = in.read<std::uint8_t>() != 0;
    if (sensors < 1 || actions < 0 || settings.history < 1)
        in.fail(fmt::format("a state lifter with {} sensors, {} actions and {} history rows", sensors,
                            actions, settings.history));
    StateLifter lifter(sensors, actions, settings);
    lifter.frozen_ = in.read<std::uint8_t>() != 0;
    lifter.count_ = in.read<std::int64_t>();
    in.readMatrix(lifter.mean_, sensors, 1);
    in.readMatrix(lifter.m2_, sensors, 1);
    return lifter;
}

bool StateLifter::sameLayout(const StateLifter& other) const {
    return nSensors() == other.nSensors() && nActions_ == other.nActions_ &&
           settings_.history == other.settings_.history &&
           settings_.includeActions == other.settings_.includeActions;
}

std::string StateLifter::describe() const {
    return fmt::format("{} sensors, {} actions, {} history rows{}, state size {}", nSensors(), nActions_,
                       settings_.history, settings_.includeActions ? "" : " without action columns",
                       stateSize());
}

} // namespace dfdrl::rl
