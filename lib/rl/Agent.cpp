#include "rl/Agent.hpp"

#include <fmt/ranges.h>

namespace dfdrl::rl {

void SettingCheck::operator()(bool ok, const char* name, const std::string& value, const char* range) const {
    if (!ok)
        throw InputError(
            fmt::format("{} setting {} = {} is out of range: {}", algorithm_, name, value, range));
}

void SettingCheck::layers(const std::vector<int>& widths, const char* name) const {
    for (const int n : widths)
        (*this)(n > 0, name, fmt::format("{}", widths), "layer widths must be positive");
}

Eigen::VectorXd Agent::act(const Eigen::Ref<const Eigen::VectorXd>& state) const {
    return actor().deterministic(state.cast<Real>()).col(0).cast<double>();
}

void Agent::replaceActor(GaussianActor<Real>& mine, const GaussianActor<Real>& given) {
    if (given.network().layerSizes() != mine.network().layerSizes())
        throw InputError(fmt::format("actor of layer sizes {} does not fit this agent's ({})",
                                     fmt::join(given.network().layerSizes(), " x "),
                                     fmt::join(mine.network().layerSizes(), " x ")));
    mine = given;
}

void Agent::writeRandomStateAndCounters(BinaryWriter& out, const Rng& rng) const {
    const Rng::State& r = rng.state();
    for (const std::uint64_t word : r.s)
        out.write(word);
    out.write<std::uint8_t>(r.hasSpareNormal ? 1 : 0);
    out.write(r.spareNormal);
    out.write<std::int64_t>(counters_.envSteps);
    out.write<std::int64_t>(counters_.updates);
    out.write<std::int64_t>(counters_.episodes);
}

void Agent::readRandomStateAndCounters(BinaryReader& in, Rng& rng) {
    Rng::State r;
    for (std::uint64_t& word : r.s)
        word = in.read<std::uint64_t>();
    r.hasSpareNormal = in.read<std::uint8_t>() != 0;
    r.spareNormal = in.read<double>();
    rng.setState(r);
    counters_.envSteps = in.read<std::int64_t>();
    counters_.updates = in.read<std::int64_t>();
    counters_.episodes = in.read<std::int64_t>();
}

} // namespace dfdrl::rl
