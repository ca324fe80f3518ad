#include "drl/PolicyLaw.hpp"

#include "control/ControlLaw.hpp"
#include "io/CaseDirectory.hpp"
#include "postProcessing/SensorLayout.hpp"
#include "rl/Checkpoint.hpp"

namespace dfdrl {

namespace {

// The deployed agent: sensors → lifted state (frozen statistics) → tanh(μ) → the actuators' amplitudes.
class PolicyLaw : public ControlLaw {
public:
    PolicyLaw(const Dictionary& d, const ControlLawContext& ctx)
        : file_(ctx.caseDir / d.getOr<std::string>("file", "training/policy")),
          sensors_(ctx.mesh, SensorLayout::readFile(CaseDirectory(ctx.caseDir).constant("sensorProperties"))),
          policy_(rl::readPolicy(file_, static_cast<int>(sensors_.nReadings()),
                                 static_cast<int>(ctx.actionScale.size()))),
          scale_(ctx.actionScale) {
        policy_.lifter.setFrozen(true);
    }
    Eigen::VectorXd action(const FlowView& flow) override {
        const Eigen::VectorXd observation = sensors_.sample(flow.p, flow.U);
        const Eigen::VectorXd state =
            started_ ? policy_.lifter.push(observation, last_) : policy_.lifter.reset(observation);
        started_ = true;
        last_ = policy_.actor.deterministic(state.cast<rl::Real>()).col(0).cast<double>();
        return scale_.cwiseProduct(last_);
    }
    std::string describe() const override {
        return fmt::format("policy {} ({}; layout {})", file_.string(), policy_.lifter.describe(),
                           sensors_.layout().name);
    }

private:
    std::filesystem::path file_;
    SensorArray sensors_;
    rl::Policy policy_;
    Eigen::VectorXd scale_;
    bool started_ = false;
    Eigen::VectorXd last_; // the agent-side action of the last period, in [−1, 1]
};

} // namespace

void registerPolicyLaw() {
    controlLaws().add("policy", [](const Dictionary& d, const ControlLawContext& c) {
        return std::make_unique<PolicyLaw>(d, c);
    });
}

} // namespace dfdrl
