#include "drl/FlowControlEnvironment.hpp"

#include <algorithm>
#include <cmath>

namespace dfdrl {

EnvironmentSettings EnvironmentSettings::read(const Dictionary& d) {
    EnvironmentSettings s;
    if (d.has("initialTime"))
        s.initialTime = d.getInRange("initialTime", 0.0, 1e300);
    s.actionsPerEpisode = d.getAtLeastOr<int>("actionsPerEpisode", s.actionsPerEpisode, 1);
    s.liftWeight = d.getInRangeOr("liftWeight", s.liftWeight, 0.0, 1e300);
    s.baselineWindow = d.getInRangeOr("baselineWindow", s.baselineWindow, 1e-300, 1e300);
    s.baselineWindowLocation = d.location("baselineWindow");
    if (d.has("rewardWindow"))
        s.rewardWindow = d.getInRange("rewardWindow", 1e-300, 1e300);
    s.rewardWindowLocation = d.location("rewardWindow");
    return s;
}

std::pair<EnvironmentSettings, ActuationSettings>
readEnvironmentProperties(const std::filesystem::path& caseDir) {
    const Dictionary d = Dictionary::readFile(CaseDirectory(caseDir).constant("controlProperties"));
    d.ignore("controller");
    std::pair<EnvironmentSettings, ActuationSettings> s;
    if (const auto env = d.optionalSubDict("environment"))
        s.first = EnvironmentSettings::read(*env);
    else
        s.first.baselineWindowLocation = d.location();
    s.second = ActuationSettings::read(d);
    d.checkAllRead();
    return s;
}

namespace {

FlowCaseOptions environmentOptions(const std::filesystem::path& caseDir, const EnvironmentSettings& s) {
    FlowCaseOptions o;
    o.startTime = s.initialTime ? *s.initialTime : CaseDirectory(caseDir).latestTime();
    o.functionObjects = false;
    o.requireOwnPlant =
        true; // episodes start from a developed flow of this case's plant (run/PlantRecord.hpp)
    return o;
}

} // namespace

FlowControlEnvironment::FlowControlEnvironment(const std::filesystem::path& caseDir)
    : FlowControlEnvironment(caseDir, readEnvironmentProperties(caseDir)) {}

FlowControlEnvironment::FlowControlEnvironment(const std::filesystem::path& caseDir,
                                               const EnvironmentSettings& settings,
                                               const ActuationSettings& actuation)
    : settings_(settings), actuation_(actuation), case_(caseDir, environmentOptions(caseDir, settings)),
      actuators_(case_.flow(), actuation_), stepsPerAction_(actuation_.stepsPerAction(case_.time().deltaT())),
      rewardSamples_(settings_.rewardWindow ? wholeTimeSteps(*settings_.rewardWindow, case_.time().deltaT(),
                                                             "rewardWindow", settings_.rewardWindowLocation)
                                            : stepsPerAction_),
      sensors_(case_.mesh(), SensorLayout::readFile(case_.caseDir().constant("sensorProperties"))) {
    if (!case_.forceSettings())
        throw InputError(
            fmt::format("{}: the environment needs a forceCoeffs function (its reward is the drag)",
                        case_.caseDir().system("controlDict").string()));
    const auto& [forceName, forceSettings] = *case_.forceSettings();
    forceSettings_ = forceSettings;
    forcePatches_ = forcePatchIds(case_.mesh(), forceSettings_.patches, forceName);
    initial_ = case_.flow().saveState();
    initialAmplitudes_ = actuators_.amplitudes();
    reward_.liftWeight = settings_.liftWeight;
    const ForceHistory history = ForceHistory::readFunctionObject(case_.caseDir().root(), forceName);
    // A window reaching before the stored run's start would take in its start-up transient unnoticed.
    const double windowStart = initial_.time - settings_.baselineWindow;
    if (!history.time().empty() && windowStart < history.time().front())
        throw InputError(
            settings_.baselineWindowLocation,
            fmt::format("the window [{:g}, {:g}] reaches before the start of the stored run at t = {:g} "
                        "({}); baselineWindow can be at most {:g}",
                        windowStart, initial_.time, history.time().front(), history.describeSources(),
                        initial_.time - history.time().front()));
    reward_.baselineCd = dfdrl::baselineDrag(history, windowStart, initial_.time);
    if (rewardSamples_ > stepsPerAction_)
        keepStoredSamples(history);
}

void FlowControlEnvironment::keepStoredSamples(const ForceHistory& history) {
    const std::vector<double>& t = history.time();
    const double dt = case_.time().deltaT();
    // the samples up to the stored state's time (a history may go on past an initialTime)
    const auto end = std::upper_bound(t.begin(), t.end(), initial_.time + 1e-6 * dt);
    const auto n = static_cast<std::ptrdiff_t>(rewardSamples_);
    if (end - t.begin() < n)
        throw InputError(
            settings_.rewardWindowLocation,
            fmt::format("rewardWindow {:g} averages the last {} samples, and {} has only {} up to the "
                        "stored state at t = {:g}",
                        *settings_.rewardWindow, rewardSamples_, history.describeSources(), end - t.begin(),
                        initial_.time));
    const std::size_t first = static_cast<std::size_t>(end - t.begin() - n);
    for (std::size_t i = first + 1; i < first + rewardSamples_; ++i)
        if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt)
            throw InputError(
                settings_.rewardWindowLocation,
                fmt::format("rewardWindow {:g} reaches back into the stored run's forces, which {} "
                            "holds at t = {:g} and {:g}, not once per time step of {:g}",
                            *settings_.rewardWindow, history.describeSources(), t[i - 1], t[i], dt));
    const std::vector<double>& cd = history.column("Cd");
    const std::vector<double>& cl = history.column("Cl");
    storedCd_.assign(cd.begin() + static_cast<std::ptrdiff_t>(first), cd.begin() + (end - t.begin()));
    storedCl_.assign(cl.begin() + static_cast<std::ptrdiff_t>(first), cl.begin() + (end - t.begin()));
}

Eigen::VectorXd FlowControlEnvironment::actionScale() const {
    return actuation_.maxAmplitudes();
}

ForceCoefficients FlowControlEnvironment::forces() const {
    return computeForceCoefficients(case_.view(), forcePatches_, forceSettings_);
}

Eigen::VectorXd FlowControlEnvironment::observe() const {
    return sensors_.sample(case_.flow().pressureAtVelocityTime(), case_.flow().U());
}

Eigen::VectorXd FlowControlEnvironment::resetEpisode(std::optional<std::uint64_t>) {
    // The plant is deterministic: the seed has nothing to draw.
    actuators_.reset(initialAmplitudes_);
    case_.flow().restoreState(initial_);
    actions_ = 0;
    windowCd_ = storedCd_;
    windowCl_ = storedCl_;
    return observe();
}

rl::StepResult FlowControlEnvironment::stepPhysical(const Eigen::VectorXd& action) {
    actuators_.setAction(action);
    cd_.clear();
    cl_.clear();
    for (int k = 0; k < stepsPerAction_; ++k) {
        actuators_.advance();
        case_.flow().advance();
        const ForceCoefficients c = forces();
        cd_.push_back(c.Cd);
        cl_.push_back(c.Cl);
    }
    ++actions_;
    rl::StepResult r;
    r.observation = observe();
    r.reward = rewardOverWindow();
    r.truncated = actions_ >= settings_.actionsPerEpisode;
    const double n = static_cast<double>(cd_.size());
    double cd = 0, cl = 0, cl2 = 0, clAbs = 0;
    for (std::size_t i = 0; i < cd_.size(); ++i) {
        cd += cd_[i] / n;
        cl += cl_[i] / n;
        cl2 += cl_[i] * cl_[i] / n;
        clAbs += std::abs(cl_[i]) / n;
    }
    r.info = {{"Cd", cd}, {"Cl", cl}, {"ClSquared", cl2}, {"ClAbs", clAbs}, {"time", case_.time().value()}};
    actuators_.addInfo(r.info, forceSettings_.magUInf, forceSettings_.lRef);
    return r;
}

double FlowControlEnvironment::rewardOverWindow() {
    if (rewardSamples_ == stepsPerAction_) // the paper's: this action's own samples
        return dragReward(reward_, cd_, cl_);
    windowCd_.insert(windowCd_.end(), cd_.begin(), cd_.end());
    windowCl_.insert(windowCl_.end(), cl_.begin(), cl_.end());
    const auto old = static_cast<std::ptrdiff_t>(windowCd_.size()) - rewardSamples_;
    if (old > 0) {
        windowCd_.erase(windowCd_.begin(), windowCd_.begin() + old);
        windowCl_.erase(windowCl_.begin(), windowCl_.begin() + old);
    }
    return dragReward(reward_, windowCd_, windowCl_);
}

std::vector<std::string> FlowControlEnvironment::describe() const {
    std::vector<std::string> lines{
        fmt::format("environment : reset to t = {:g}, {} actions of {} steps per episode", initial_.time,
                    settings_.actionsPerEpisode, stepsPerAction_),
        fmt::format(
            "reward      : C_D,baseline {:.4f} (stored run, [{:g}, {:g}]) - <C_D> - {:g} |<C_L>|, <> over "
            "the last {} steps{}",
            reward_.baselineCd, initial_.time - settings_.baselineWindow, initial_.time, reward_.liftWeight,
            rewardSamples_,
            rewardSamples_ == stepsPerAction_ ? " (the action's)"
                                              : fmt::format(" ({:g})", *settings_.rewardWindow)),
        fmt::format("sensors     : {} ({} readings)", sensors_.layout().name, sensors_.nReadings())};
    for (const std::string& line : actuators_.describe())
        lines.push_back(line);
    return lines;
}

} // namespace dfdrl
