#include "control/ControlLaw.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/ranges.h>

#include "core/Libraries.hpp"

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
        return r;
    }();
    return registry;
}

namespace {

/// The laws that live in a library of their own, by name, and that library.
const std::map<std::string, std::string>& lawLibraries() {
    static const std::map<std::string, std::string> libraries{{"policy", "dfdrlRL"}};
    return libraries;
}

} // namespace

std::vector<std::string> controlLawNames() {
    std::vector<std::string> names = controlLaws().names();
    for (const auto& [name, library] : lawLibraries())
        if (!controlLaws().has(name))
            names.push_back(name);
    std::sort(names.begin(), names.end());
    return names;
}

std::unique_ptr<ControlLaw> createControlLaw(const std::string& type, const SourceLocation& where,
                                             const Dictionary& d, const ControlLawContext& context) {
    if (const auto it = lawLibraries().find(type); it != lawLibraries().end() && !controlLaws().has(type))
        loadLibrary(it->second, where);
    return controlLaws().create(type, where, d, context);
}

} // namespace dfdrl
