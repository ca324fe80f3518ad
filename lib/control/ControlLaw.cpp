#include "control/ControlLaw.hpp"

#include <cmath>
#include <numbers>

#include <fmt/ranges.h>

#include "io/CaseDirectory.hpp"
#include "postProcessing/SensorLayout.hpp"
#include "rl/Checkpoint.hpp"

namespace dfdrl {

namespace {

/// `key` for each of the n components of the action (one per actuator): one number for all, or a list of
/// one number per component, each in [lo, hi]; `fallback` for all when the key is absent (none: required).
Eigen::VectorXd perComponent(const Dictionary& d, const std::string& key, Eigen::Index n, double lo,
                             double hi, std::optional<double> fallback = std::nullopt) {
    if (!d.has(key) && fallback)
        return Eigen::VectorXd::Constant(n, *fallback);
    if (!d.has(key) || !d.node()[key].IsSequence())
        return Eigen::VectorXd::Constant(n, d.getInRange(key, lo, hi));
    const std::vector<double> v = d.get<std::vector<double>>(key);
    if (static_cast<Eigen::Index>(v.size()) != n)
        throw d.error(key,
                      fmt::format("{} values for an action of {} components: give one per actuator, or one "
                                  "number for all",
                                  v.size(), n));
    for (double x : v)
        if (!(x >= lo && x <= hi))
            throw d.error(key,
                          fmt::format("value {:g} is outside the allowed range [{:g}, {:g}]", x, lo, hi));
    return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

/// "1.5" for one component, "[1.5, 2]" for several: as the values are written in the file.
std::string components(const Eigen::VectorXd& v) {
    if (v.size() == 1)
        return fmt::format("{:g}", v[0]);
    return fmt::format("[{:g}]", fmt::join(v.begin(), v.end(), ", "));
}

class ConstantLaw : public ControlLaw {
public:
    ConstantLaw(const Dictionary& d, const ControlLawContext& ctx)
        : amplitude_(perComponent(d, "amplitude", ctx.actionScale.size(), -1e300, 1e300)) {}
    Eigen::VectorXd action(const FlowView&) override { return amplitude_; }
    std::string describe() const override {
        return fmt::format("constant, amplitude {}", components(amplitude_));
    }

private:
    Eigen::VectorXd amplitude_;
};

class SinusoidLaw : public ControlLaw {
public:
    SinusoidLaw(const Dictionary& d, const ControlLawContext& ctx)
        : amplitude_(perComponent(d, "amplitude", ctx.actionScale.size(), -1e300, 1e300)),
          frequency_(perComponent(d, "frequency", ctx.actionScale.size(), 0.0, 1e300)),
          phase_(perComponent(d, "phase", ctx.actionScale.size(), -1e300, 1e300, 0.0)),
          offset_(perComponent(d, "offset", ctx.actionScale.size(), -1e300, 1e300, 0.0)) {}
    Eigen::VectorXd action(const FlowView& flow) override {
        Eigen::VectorXd a(amplitude_.size());
        for (Eigen::Index k = 0; k < a.size(); ++k)
            a[k] = offset_[k] + amplitude_[k] * std::sin(2.0 * std::numbers::pi * frequency_[k] * flow.time +
                                                         phase_[k] * std::numbers::pi / 180.0);
        return a;
    }
    std::string describe() const override {
        return fmt::format("sinusoid, amplitude {}, frequency {}, phase {} deg, offset {}",
                           components(amplitude_), components(frequency_), components(phase_),
                           components(offset_));
    }

private:
    Eigen::VectorXd amplitude_, frequency_, phase_, offset_;
};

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

ControlLawRegistry& controlLaws() {
    static ControlLawRegistry registry = [] {
        ControlLawRegistry r("controller type");
        r.add("constant", [](const Dictionary& d, const ControlLawContext& c) {
            return std::make_unique<ConstantLaw>(d, c);
        });
        r.add("sinusoid", [](const Dictionary& d, const ControlLawContext& c) {
            return std::make_unique<SinusoidLaw>(d, c);
        });
        r.add("policy", [](const Dictionary& d, const ControlLawContext& c) { return std::make_unique<PolicyLaw>(d, c); });
        return r;
    }();
    return registry;
}

} // namespace dfdrl
