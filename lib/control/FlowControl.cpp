#include "control/FlowControl.hpp"

namespace dfdrl {

std::unique_ptr<FlowControl> FlowControl::read(FlowCase& flowCase) {
    const std::filesystem::path file = flowCase.caseDir().constant("controlProperties");
    if (!std::filesystem::exists(file))
        return nullptr;
    const Dictionary d = Dictionary::readFile(file);
    d.ignore("environment");
    const Dictionary controller = d.subDict("controller");
    std::vector<std::string> types = controlLawNames();
    types.insert(types.begin(), "none");
    const std::string type = controller.getChoice("type", types);
    std::unique_ptr<FlowControl> control;
    if (type != "none") {
        const ActuationSettings settings = ActuationSettings::read(d);
        const ControlLawContext context{flowCase.caseDir().root(), flowCase.mesh(), settings.maxAmplitudes()};
        control = std::make_unique<FlowControl>(
            flowCase, settings, createControlLaw(type, controller.location("type"), controller, context));
    } else {
        // Uncontrolled: the other settings may stay in the file for the next controlled run.
        for (const std::string& key : controller.keys())
            controller.ignore(key);
        ActuationSettings::ignore(d);
    }
    d.checkAllRead();
    return control;
}

FlowControl::FlowControl(FlowCase& flowCase, const ActuationSettings& actuation,
                         std::unique_ptr<ControlLaw> law)
    : case_(flowCase), actuators_(flowCase.flow(), actuation),
      stepsPerAction_(actuation.stepsPerAction(flowCase.time().deltaT())), law_(std::move(law)) {
    // Mid-action (a restart): the action of the period under way, the amplitudes as written.
    // (An open-loop law gives the same action again; a policy sees the flow of now.)
    const long index = flowCase.time().timeIndex();
    if (index % stepsPerAction_ != 0)
        actuators_.setAction(lawAction(index - index % stepsPerAction_));
}

Eigen::VectorXd FlowControl::lawAction(long timeIndex) {
    // The law sees t = n Δt, not the case's time: that starts from the folder's name (rounded) after a
    // restart, and an open-loop law would then differ at round-off.
    return law_->action(case_.view(case_.time().stepTime(timeIndex)));
}

void FlowControl::beforeStep() {
    const long index = case_.time().timeIndex();
    if (index % stepsPerAction_ == 0)
        actuators_.setAction(lawAction(index));
    actuators_.advance();
}

std::vector<std::string> FlowControl::describe() const {
    std::vector<std::string> lines{
        fmt::format("controller  : {}", law_->describe()),
        fmt::format("actuation   : {} actuator(s), {} steps per action", actuators_.size(), stepsPerAction_)};
    for (const std::string& line : actuators_.describe())
        lines.push_back(line);
    return lines;
}

} // namespace dfdrl
