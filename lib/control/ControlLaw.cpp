#include "control/ControlLaw.hpp"

#include <cmath>
#include <numbers>

namespace dfdrl {

namespace {

class ConstantLaw : public ControlLaw {
public:
    explicit ConstantLaw(const Dictionary& d) : amplitude_(d.get<double>("amplitude")) {}
    double action(double, const Eigen::VectorXd&) override { return amplitude_; }
    std::string describe() const override { return fmt::format("constant, amplitude {:g}", amplitude_); }

private:
    double amplitude_;
};

class SinusoidLaw : public ControlLaw {
public:
    explicit SinusoidLaw(const Dictionary& d)
        : amplitude_(d.get<double>("amplitude")), frequency_(d.getInRange("frequency", 0.0, 1e300)),
          phase_(d.getOr<double>("phase", 0.0)), offset_(d.getOr<double>("offset", 0.0)) {}
    double action(double time, const Eigen::VectorXd&) override {
        return offset_ + amplitude_ * std::sin(2.0 * std::numbers::pi * frequency_ * time + phase_ * std::numbers::pi / 180.0);
    }
    std::string describe() const override {
        return fmt::format("sinusoid, amplitude {:g}, frequency {:g}, phase {:g} deg, offset {:g}", amplitude_,
                           frequency_, phase_, offset_);
    }

private:
    double amplitude_, frequency_, phase_, offset_;
};

} // namespace

ControlLawRegistry& controlLaws() {
    static ControlLawRegistry registry = [] {
        ControlLawRegistry r("controller type");
        r.add("constant", [](const Dictionary& d) { return std::make_unique<ConstantLaw>(d); });
        r.add("sinusoid", [](const Dictionary& d) { return std::make_unique<SinusoidLaw>(d); });
        return r;
    }();
    return registry;
}

} // namespace dfdrl
