#include "control/ControlLaw.hpp"

#include <cmath>
#include <numbers>

#include "io/CaseDirectory.hpp"
#include "postProcessing/SensorLayout.hpp"
#include "rl/Checkpoint.hpp"

namespace dfdrl {

namespace {

class ConstantLaw : public ControlLaw {
public:
    explicit ConstantLaw(const Dictionary& d) : amplitude_(d.get<double>("amplitude")) {}
    double action(const FlowView&) override { return amplitude_; }
    std::string describe() const override { return fmt::format("constant, amplitude {:g}", amplitude_); }

private:
    double amplitude_;
};

class SinusoidLaw : public ControlLaw {
public:
    explicit SinusoidLaw(const Dictionary& d)
        : amplitude_(d.get<double>("amplitude")), frequency_(d.getInRange("frequency", 0.0, 1e300)),
          phase_(d.getOr<double>("phase", 0.0)), offset_(d.getOr<double>("offset", 0.0)) {}
    double action(const FlowView& flow) override {
        return offset_ +
               amplitude_ * std::sin(2.0 * std::numbers::pi * frequency_ * flow.time + phase_ * std::numbers::pi / 180.0);
    }
    std::string describe() const override {
        return fmt::format("sinusoid, amplitude {:g}, frequency {:g}, phase {:g} deg, offset {:g}", amplitude_,
                           frequency_, phase_, offset_);
    }

private:
    double amplitude_, frequency_, phase_, offset_;
};

// The deployed agent: sensors → lifted state (frozen statistics) → tanh(μ) → jet amplitude.
class PolicyLaw : public ControlLaw {
public:
    PolicyLaw(const Dictionary& d, const ControlLawContext& ctx)
        : file_(ctx.caseDir / d.getOr<std::string>("file", "training/policy")),
          sensors_(ctx.mesh, SensorLayout::readFile(CaseDirectory(ctx.caseDir).constant("sensorProperties"))),
          policy_(rl::readPolicy(file_, static_cast<int>(sensors_.nReadings()), 1)), scale_(ctx.maxAmplitude) {
        policy_.lifter.setFrozen(true);
    }
    double action(const FlowView& flow) override {
        const Eigen::VectorXd observation = sensors_.sample(flow.p, flow.U);
        const Eigen::VectorXd state =
            started_ ? policy_.lifter.push(observation, last_) : policy_.lifter.reset(observation);
        started_ = true;
        last_ = policy_.actor.deterministic(state.cast<rl::Real>()).col(0).cast<double>();
        return scale_ * last_[0];
    }
    std::string describe() const override {
        return fmt::format("policy {} ({}; layout {})", file_.string(), policy_.lifter.describe(),
                           sensors_.layout().name);
    }

private:
    std::filesystem::path file_;
    SensorArray sensors_;
    rl::Policy policy_;
    double scale_;
    bool started_ = false;
    Eigen::VectorXd last_; // the agent-side action of the last period, in [−1, 1]
};

} // namespace

ControlLawRegistry& controlLaws() {
    static ControlLawRegistry registry = [] {
        ControlLawRegistry r("controller type");
        r.add("constant", [](const Dictionary& d, const ControlLawContext&) { return std::make_unique<ConstantLaw>(d); });
        r.add("sinusoid", [](const Dictionary& d, const ControlLawContext&) { return std::make_unique<SinusoidLaw>(d); });
        r.add("policy", [](const Dictionary& d, const ControlLawContext& c) { return std::make_unique<PolicyLaw>(d, c); });
        return r;
    }();
    return registry;
}

} // namespace dfdrl
