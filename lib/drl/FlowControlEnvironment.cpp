#include "drl/FlowControlEnvironment.hpp"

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
    return s;
}

std::pair<EnvironmentSettings, ActuationSettings> readEnvironmentProperties(const std::filesystem::path& caseDir) {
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
    o.requireOwnPlant = true; // episodes start from a developed flow of this case's plant (run/PlantRecord.hpp)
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
      sensors_(case_.mesh(), SensorLayout::readFile(case_.caseDir().constant("sensorProperties"))) {
    if (!case_.forceSettings())
        throw InputError(fmt::format("{}: the environment needs a forceCoeffs function (its reward is the drag)",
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
        throw InputError(settings_.baselineWindowLocation,
                         fmt::format("the window [{:g}, {:g}] reaches before the start of the stored run at t = {:g} "
                                     "({}); baselineWindow can be at most {:g}",
                                     windowStart, initial_.time, history.time().front(), history.describeSources(),
                                     initial_.time - history.time().front()));
    reward_.baselineCd = dfdrl::baselineDrag(history, windowStart, initial_.time);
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
    r.reward = dragReward(reward_, cd_, cl_);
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

std::vector<std::string> FlowControlEnvironment::describe() const {
    std::vector<std::string> lines{
        fmt::format("environment : reset to t = {:g}, {} actions of {} steps per episode", initial_.time,
                    settings_.actionsPerEpisode, stepsPerAction_),
        fmt::format("reward      : C_D,baseline {:.4f} (stored run, [{:g}, {:g}]) - <C_D> - {:g} |<C_L>|",
                    reward_.baselineCd, initial_.time - settings_.baselineWindow, initial_.time,
                    reward_.liftWeight),
        fmt::format("sensors     : {} ({} readings)", sensors_.layout().name, sensors_.nReadings())};
    for (const std::string& line : actuators_.describe())
        lines.push_back(line);
    return lines;
}

} // namespace dfdrl
