#include "rl/StateLifter.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dfdrl::rl {

namespace {
// The byte of the standardisation in files.  1 was "standardise: true" before the modes, when the running
// statistics were applied before storage; it is read as running and flagged (legacyStandardised()).
constexpr std::uint8_t codeNone = 0, codeLegacy = 1, codeRunning = 2, codeWindow = 3;

std::uint8_t code(Standardisation s) {
    switch (s) {
    case Standardisation::none:
        return codeNone;
    case Standardisation::window:
        return codeWindow;
    case Standardisation::running:
        return codeRunning;
    }
    return codeNone;
}
} // namespace

std::string standardisationName(Standardisation s) {
    switch (s) {
    case Standardisation::none:
        return "none";
    case Standardisation::window:
        return "window";
    case Standardisation::running:
        return "running";
    }
    return "none";
}

Standardisation standardisationFromName(const std::string& name) {
    for (const Standardisation s : {Standardisation::none, Standardisation::window, Standardisation::running})
        if (standardisationName(s) == name)
            return s;
    throw InputError(fmt::format("unknown standardisation '{}'; valid: none, window, running", name));
}

Eigen::VectorXd StateTransform::apply(const Eigen::Ref<const Eigen::VectorXd>& stored) const {
    if (identity())
        return stored;
    return (stored - shift).cwiseProduct(scale);
}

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
    if (settings.standardisation == Standardisation::window && settings.history < 2)
        throw InputError(fmt::format("state lifter: window standardisation needs at least 2 history rows "
                                     "(a one-row window z-scores every reading to 0), history is {}",
                                     settings.history));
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

StateLifter StateLifter::withStatistics(int nSensors, int nActions, const StateLifterSettings& settings,
                                        long count, const Eigen::VectorXd& mean, const Eigen::VectorXd& m2) {
    if (mean.size() != nSensors || m2.size() != nSensors || count < 0)
        throw InputError(fmt::format("state lifter statistics for {} sensors: {} means, {} sums of squares, "
                                     "count {}",
                                     nSensors, mean.size(), m2.size(), count));
    StateLifter lifter(nSensors, nActions, settings);
    lifter.count_ = count;
    lifter.mean_ = mean;
    lifter.m2_ = m2;
    return lifter;
}

Eigen::VectorXd StateLifter::inverseStandardDeviation() const {
    const Eigen::VectorXd sd = standardDeviation();
    Eigen::VectorXd inv(nSensors());
    for (int c = 0; c < nSensors(); ++c)
        inv[c] = sd[c] > 1e-12 * (1.0 + std::abs(mean_[c])) ? 1.0 / sd[c] : 1.0;
    return inv;
}

Eigen::VectorXd StateLifter::storedState(int stream) const {
    const History& h = history(stream);
    const int m = settings_.history, i = nSensors(), cols = nColumns();
    // Per sensor: stored = a (reading - b); running stores raw readings and leaves a and b to transform().
    Eigen::MatrixXd window(m, i);
    for (int r = 0; r < m; ++r)
        window.row(r) = h.sensors.row((h.newest + 1 + r) % m); // r = 0 the oldest
    Eigen::VectorXd a = Eigen::VectorXd::Constant(i, settings_.sensorScale), b = Eigen::VectorXd::Zero(i);
    if (settings_.standardisation == Standardisation::running)
        a.setOnes();
    if (settings_.standardisation == Standardisation::window) {
        b = window.colwise().mean().transpose();
        for (int c = 0; c < i; ++c) {
            const double sd = std::sqrt((window.col(c).array() - b[c]).square().mean());
            // A constant column (e.g. right after reset) is all zeros, as StandardScaler makes it.
            a[c] = sd > 1e-12 * (1.0 + std::abs(b[c])) ? settings_.sensorScale / sd : 0.0;
        }
    }
    Eigen::VectorXd s(stateSize());
    for (int r = 0; r < m; ++r) {
        const int slot = (h.newest + 1 + r) % m;
        for (int c = 0; c < i; ++c)
            s[r * cols + c] = a[c] * (window(r, c) - b[c]);
        if (settings_.includeActions)
            for (int c = 0; c < nActions_; ++c)
                s[r * cols + i + c] = settings_.actionScale * h.actions(slot, c);
    }
    return s;
}

StateTransform StateLifter::transform() const {
    if (settings_.standardisation != Standardisation::running)
        return {};
    const int m = settings_.history, i = nSensors(), cols = nColumns();
    const Eigen::VectorXd inv = inverseStandardDeviation();
    StateTransform t{Eigen::VectorXd::Zero(stateSize()), Eigen::VectorXd::Ones(stateSize())};
    for (int r = 0; r < m; ++r)
        for (int c = 0; c < i; ++c) {
            t.shift[r * cols + c] = mean_[c];
            t.scale[r * cols + c] = settings_.sensorScale * inv[c];
        }
    return t;
}

Eigen::VectorXd StateLifter::state(int stream) const {
    return transform().apply(storedState(stream));
}

void StateLifter::write(BinaryWriter& out) const {
    out.write<std::int32_t>(nSensors());
    out.write<std::int32_t>(nActions_);
    out.write<std::int32_t>(settings_.history);
    out.write(settings_.sensorScale);
    out.write(settings_.actionScale);
    out.write<std::uint8_t>(settings_.includeActions ? 1 : 0);
    out.write<std::uint8_t>(code(settings_.standardisation));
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
    const auto standardisation = in.read<std::uint8_t>();
    if (standardisation > codeWindow)
        in.fail(fmt::format("unknown standardisation code {}", standardisation));
    settings.standardisation = standardisation == codeNone     ? Standardisation::none
                               : standardisation == codeWindow ? Standardisation::window
                                                               : Standardisation::running;
    if (sensors < 1 || actions < 0 || settings.history < 1 ||
        (settings.standardisation == Standardisation::window && settings.history < 2))
        in.fail(
            fmt::format("a state lifter with {} sensors, {} actions and {} history rows ({} standardisation)",
                        sensors, actions, settings.history, standardisationName(settings.standardisation)));
    StateLifter lifter(sensors, actions, settings);
    lifter.legacy_ = standardisation == codeLegacy;
    lifter.frozen_ = in.read<std::uint8_t>() != 0;
    lifter.count_ = in.read<std::int64_t>();
    in.readMatrix(lifter.mean_, sensors, 1);
    in.readMatrix(lifter.m2_, sensors, 1);
    return lifter;
}

bool StateLifter::sameLayout(const StateLifter& other) const {
    return nSensors() == other.nSensors() && nActions_ == other.nActions_ &&
           settings_.history == other.settings_.history &&
           settings_.includeActions == other.settings_.includeActions &&
           settings_.standardisation == other.settings_.standardisation;
}

std::string StateLifter::describe() const {
    return fmt::format("{} sensors, {} actions, {} history rows{}, {} standardisation, state size {}",
                       nSensors(), nActions_, settings_.history,
                       settings_.includeActions ? "" : " without action columns",
                       standardisationName(settings_.standardisation), stateSize());
}

} // namespace dfdrl::rl
