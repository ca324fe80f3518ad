#include "control/JetControl.hpp"

namespace dfdrl {

std::unique_ptr<JetControl> JetControl::read(FlowCase& flowCase) {
    const std::filesystem::path file = flowCase.caseDir().constant("controlProperties");
    if (!std::filesystem::exists(file))
        return nullptr;
    const Dictionary d = Dictionary::readFile(file);
    d.ignore("environment");
    const Dictionary controller = d.subDict("controller");
    std::vector<std::string> types = controlLaws().names();
    types.insert(types.begin(), "none");
    const std::string type = controller.getChoice("type", types);
    std::unique_ptr<JetControl> control;
    if (type != "none") {
        const std::optional<Dictionary> actuation = d.optionalSubDict("actuation");
        ActuationSettings settings;
        if (actuation)
            settings = ActuationSettings::read(*actuation);
        else
            settings.signalLocation = settings.intervalLocation = d.location();
        const ControlLawContext context{flowCase.caseDir().root(), flowCase.mesh(), settings.maxAmplitude};
        control = std::make_unique<JetControl>(
            flowCase, settings, controlLaws().create(type, controller.location("type"), controller, context));
    } else {
        // Uncontrolled: the other settings may stay in the file for the next controlled run.
        for (const std::string& key : controller.keys())
            controller.ignore(key);
        d.ignore("actuation");
    }
    d.checkAllRead();
    return control;
}

JetControl::JetControl(FlowCase& flowCase, const ActuationSettings& actuation, std::unique_ptr<ControlLaw> law)
    : case_(flowCase), actuator_(flowCase.flow(), actuation),
      stepsPerAction_(actuation.stepsPerAction(flowCase.flow().deltaT())), law_(std::move(law)) {
    // Mid-action (a restart): the action of the period under way, the amplitude as written.
    // (An open-loop law gives the same action again; a policy sees the flow of now.)
    const IncompressibleFlow& flow = flowCase.flow();
    if (flow.timeIndex() % stepsPerAction_ != 0) {
        const long start = flow.timeIndex() - flow.timeIndex() % stepsPerAction_;
        actuator_.setAction(law_->action(flowCase.view(static_cast<double>(start) * flow.deltaT())));
    }
}

void JetControl::beforeStep() {
    const IncompressibleFlow& flow = case_.flow();
    if (flow.timeIndex() % stepsPerAction_ == 0)
        actuator_.setAction(law_->action(case_.view()));
    actuator_.advance();
}

std::vector<std::string> JetControl::describe() const {
    const ActuationSettings& s = actuator_.settings();
    return {fmt::format("controller  : {}", law_->describe()),
            fmt::format("actuation   : signal '{}' on {} jets, |a| <= {:g}, smoothing {:g}, {} steps per action",
                        s.signal, actuator_.jets().size(), s.maxAmplitude, s.smoothing, stepsPerAction_)};
}

} // namespace dfdrl
