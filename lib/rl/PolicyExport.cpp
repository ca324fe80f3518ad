#include "rl/PolicyExport.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/Version.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dictionary.hpp"
#include "io/NpzArchive.hpp"

namespace dfdrl::rl {

namespace {
constexpr int formatVersion = 1;

/// A required whole number of at least `minimum`.
template <class T> T atLeast(const Dictionary& d, const std::string& key, T minimum) {
    const T value = d.get<T>(key);
    if (value < minimum)
        throw d.error(key, fmt::format("must be at least {}, not {}", minimum, value));
    return value;
}

std::string numbers(const Eigen::VectorXd& v) {
    return fmt::format("[{}]", fmt::join(v.data(), v.data() + v.size(), ", ")); // shortest round-trip form
}
} // namespace

bool isExportedPolicy(const std::filesystem::path& file) {
    return file.extension() == ".json";
}

void exportPolicy(const Policy& policy, const std::filesystem::path& json) {
    const Mlp<Real>& net = policy.actor.network();
    std::map<std::string, NpyArray> arrays;
    std::vector<std::string> names;
    for (int l = 0; l < net.nLayers(); ++l) {
        const auto W = net.weight(net.parameters(), l);
        const auto b = net.bias(net.parameters(), l);
        NpyArray w{{static_cast<long>(W.rows()), static_cast<long>(W.cols())}, {}, true};
        for (Eigen::Index i = 0; i < W.rows(); ++i)
            for (Eigen::Index j = 0; j < W.cols(); ++j)
                w.values.push_back(W(i, j));
        arrays[fmt::format("W{}", l)] = std::move(w);
        arrays[fmt::format("b{}", l)] =
            NpyArray{{static_cast<long>(b.size())}, {b.data(), b.data() + b.size()}, true};
        names.push_back(fmt::format("\"W{}\", \"b{}\"", l, l));
    }
    std::filesystem::path weights = json;
    weights.replace_extension(".npz");
    writeNpz(weights, arrays);

    const StateLifter& lifter = policy.lifter;
    const StateLifterSettings& s = lifter.settings();
    const std::string text = fmt::format(
        R"json({{
  "format": "dfdrl policy",
  "version": {},
  "build": "{}",
  "weights": "{}",
  "observationSize": {},
  "actionSize": {},
  "actor": {{
    "layers": [{}],
    "hiddenActivation": "relu",
    "parameters": [{}],
    "output": "rows 0 .. actionSize-1: the mean mu; rows actionSize .. 2 actionSize-1: the log standard deviation",
    "action": "tanh(mu)"
  }},
  "state": {{
    "layout": "history rows, oldest first, flattened row by row; each row the sensors, then the actions if includeActions",
    "history": {},
    "sensorScale": {},
    "actionScale": {},
    "includeActions": {},
    "standardisation": "{}",
    "count": {},
    "mean": {},
    "m2": {}
  }}
}}
)json",
        formatVersion, buildVersion(), weights.filename().string(), policy.observationSize(),
        policy.actionSize(), fmt::join(net.layerSizes(), ", "), fmt::join(names, ", "), s.history,
        s.sensorScale, s.actionScale, s.includeActions ? "true" : "false",
        standardisationName(s.standardisation), lifter.nReadings(), numbers(lifter.mean()),
        numbers(lifter.sumOfSquaredDeviations()));
    writeFileAtomically(json, text);
}

Policy importPolicy(const std::filesystem::path& json) {
    const Dictionary d = Dictionary::readFile(json);
    if (d.get<std::string>("format") != "dfdrl policy")
        throw d.error("format", "not an exported dfdrl policy (format: \"dfdrl policy\")");
    const int version = d.get<int>("version");
    if (version != formatVersion)
        throw d.error("version",
                      fmt::format("format version {} (this build reads {})", version, formatVersion));
    d.ignore("build");
    const int nObs = atLeast<int>(d, "observationSize", 1), nAct = atLeast<int>(d, "actionSize", 1);

    const Dictionary a = d.subDict("actor");
    const std::vector<int> layers = a.get<std::vector<int>>("layers");
    a.getChoice("hiddenActivation", {"relu"});
    a.ignore("parameters");
    a.ignore("output");
    a.ignore("action");
    const Dictionary st = d.subDict("state");
    st.ignore("layout");
    StateLifterSettings settings;
    settings.history = atLeast<int>(st, "history", 1);
    settings.sensorScale = st.get<double>("sensorScale");
    settings.actionScale = st.get<double>("actionScale");
    settings.includeActions = st.get<bool>("includeActions");
    settings.standardisation =
        standardisationFromName(st.getChoice("standardisation", {"none", "window", "running"}));
    const long count = atLeast<long>(st, "count", 0L);
    const std::vector<double> mean = st.get<std::vector<double>>("mean"),
                              m2 = st.get<std::vector<double>>("m2");
    const std::filesystem::path weights = json.parent_path() / d.get<std::string>("weights");
    d.checkAllRead();
    if (static_cast<int>(mean.size()) != nObs || static_cast<int>(m2.size()) != nObs)
        throw st.error("mean", fmt::format("{} means and {} sums of squares for {} sensors", mean.size(),
                                           m2.size(), nObs));
    StateLifter lifter = StateLifter::withStatistics(nObs, nAct, settings, count,
                                                     Eigen::Map<const Eigen::VectorXd>(mean.data(), nObs),
                                                     Eigen::Map<const Eigen::VectorXd>(m2.data(), nObs));
    if (layers.size() < 2 || layers.front() != lifter.stateSize() || layers.back() != 2 * nAct)
        throw a.error("layers",
                      fmt::format("layers [{}] do not fit a state of size {} ({}) and {} actions",
                                  fmt::join(layers, ", "), lifter.stateSize(), lifter.describe(), nAct));

    const auto arrays = readNpz(weights);
    Rng unused(0); // every parameter is overwritten
    GaussianActor<Real> actor(layers.front(), nAct, std::vector<int>(layers.begin() + 1, layers.end() - 1),
                              unused);
    Mlp<Real>& net = actor.network();
    for (int l = 0; l < net.nLayers(); ++l) {
        auto take = [&](const std::string& name, long rows, long cols) -> const NpyArray& {
            const auto it = arrays.find(name);
            if (it == arrays.end())
                throw IOError(fmt::format("{}: no array {} (the layers [{}] need W0, b0 … W{}, b{})",
                                          weights.string(), name, fmt::join(layers, ", "), net.nLayers() - 1,
                                          net.nLayers() - 1));
            const std::vector<long> expected = cols ? std::vector<long>{rows, cols} : std::vector<long>{rows};
            if (it->second.shape != expected)
                throw IOError(fmt::format("{}: {} has shape ({}), the layers need ({})", weights.string(),
                                          name, fmt::join(it->second.shape, ", "),
                                          fmt::join(expected, ", ")));
            return it->second;
        };
        auto W = net.weight(net.parameters(), l);
        auto b = net.bias(net.parameters(), l);
        const NpyArray& w = take(fmt::format("W{}", l), W.rows(), W.cols());
        const NpyArray& bias = take(fmt::format("b{}", l), b.size(), 0);
        for (Eigen::Index i = 0; i < W.rows(); ++i)
            for (Eigen::Index j = 0; j < W.cols(); ++j)
                W(i, j) = static_cast<Real>(w.values[i * W.cols() + j]);
        for (Eigen::Index i = 0; i < b.size(); ++i)
            b[i] = static_cast<Real>(bias.values[i]);
    }
    lifter.setFrozen(true);
    return {std::move(actor), std::move(lifter)};
}

} // namespace dfdrl::rl
