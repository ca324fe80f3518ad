#include "rl/AgentProperties.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <unistd.h>

#include "rl/Real.hpp"

namespace dfdrl::rl {

namespace {

/// Transitions of one sensor and one action that fit in the physical memory: a bound on bufferSize
/// checked before the buffer is allocated.
long maxBufferSize() {
    const long bytesPerTransition =
        4 * sizeof(Real) + sizeof(std::uint8_t) + sizeof(std::int32_t); // s a s' r, terminal, n
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || pageSize <= 0)
        return std::numeric_limits<long>::max();
    return pages / bytesPerTransition * pageSize;
}

std::string lowerCase(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

StateLifterSettings readLifter(const Dictionary& d, std::string& type) {
    type = d.getChoiceOr("type", "dynamicFeature", {"dynamicFeature", "vanilla"});
    StateLifterSettings s = type == "vanilla" ? StateLifterSettings::vanilla() : StateLifterSettings{};
    if (type == "dynamicFeature") {
        s.history = d.getAtLeastOr<int>("history", s.history, 1);
        s.actionScale = d.getOr<double>("actionScale", s.actionScale);
    }
    s.sensorScale = d.getOr<double>("sensorScale", s.sensorScale);
    // The boolean `standardise` of earlier versions: true was running statistics, false none.
    if (d.has("standardise") && d.has("standardisation"))
        throw d.error("standardise", "give either standardisation (none, window, running) or the older "
                                     "standardise (true = running, false = none), not both");
    if (d.has("standardise"))
        s.standardisation = d.get<bool>("standardise") ? Standardisation::running : Standardisation::none;
    s.standardisation = standardisationFromName(d.getChoiceOr(
        "standardisation", standardisationName(s.standardisation), {"none", "window", "running"}));
    if (s.standardisation == Standardisation::window && s.history < 2)
        throw d.error("standardisation",
                      fmt::format("window z-scores each sensor over the {} rows of the state: "
                                  "it needs a dynamicFeature state with history >= 2",
                                  s.history));
    return s;
}

std::optional<int> readThreads(const Dictionary& d) {
    try {
        return parseThreads(d.getOr<std::string>("threads", "auto"));
    } catch (const std::invalid_argument& e) {
        throw d.error("threads", e.what());
    }
}

SacSettings readSac(const Dictionary& d) {
    SacSettings s;
    s.actorHidden = d.getOr<std::vector<int>>("actorHidden", s.actorHidden);
    s.criticHidden = d.getOr<std::vector<int>>("criticHidden", s.criticHidden);
    s.actorLearningRate = d.getInRangeOr("actorLearningRate", s.actorLearningRate, 1e-300, 1.0);
    s.criticLearningRate = d.getInRangeOr("criticLearningRate", s.criticLearningRate, 1e-300, 1.0);
    s.alphaLearningRate = d.getInRangeOr("alphaLearningRate", s.alphaLearningRate, 1e-300, 1.0);
    s.gamma = d.getInRangeOr("gamma", s.gamma, 0.0, 1.0);
    s.tau = d.getInRangeOr("tau", s.tau, 1e-300, 1.0);
    s.alpha = d.getInRangeOr("alpha", s.alpha, 1e-300, 1e300);
    s.autoAlpha = d.getOr<bool>("autoAlpha", s.autoAlpha);
    if (d.has("targetEntropy"))
        s.targetEntropy = d.get<double>("targetEntropy");
    s.batchSize = d.getOr<int>("batchSize", s.batchSize);
    s.bufferSize = d.getOr<long>("bufferSize", s.bufferSize);
    if (s.batchSize > s.bufferSize) // no batch could ever be drawn: a training without updates
        throw d.error("batchSize",
                      fmt::format("batchSize {} exceeds bufferSize {}", s.batchSize, s.bufferSize));
    if (s.bufferSize > maxBufferSize())
        throw d.error("bufferSize",
                      fmt::format("bufferSize {} does not fit in this machine's memory (at most {} "
                                  "transitions of the smallest size)",
                                  s.bufferSize, maxBufferSize()));
    s.warmupSteps = d.getOr<long>("warmupSteps", s.warmupSteps);
    s.updatesPerStep = d.getOr<int>("updatesPerStep", s.updatesPerStep);
    s.nStep = d.getOr<int>("nStep", s.nStep);
    s.threads = readThreads(d);
    try {
        s.validate();
    } catch (const InputError& e) {
        throw InputError(d.location(), e.what());
    }
    return s;
}

PpoSettings readPpo(const Dictionary& d) {
    PpoSettings s = d.getChoiceOr("preset", "none", {"none", "rabault2019"}) == "rabault2019"
                        ? PpoSettings::rabault2019()
                        : PpoSettings{};
    s.actorHidden = d.getOr<std::vector<int>>("actorHidden", s.actorHidden);
    s.valueHidden = d.getOr<std::vector<int>>("valueHidden", s.valueHidden);
    s.actorLearningRate = d.getInRangeOr("actorLearningRate", s.actorLearningRate, 1e-300, 1.0);
    s.valueLearningRate = d.getInRangeOr("valueLearningRate", s.valueLearningRate, 1e-300, 1.0);
    s.gamma = d.getInRangeOr("gamma", s.gamma, 0.0, 1.0);
    s.lambda = d.getInRangeOr("lambda", s.lambda, 0.0, 1.0);
    s.clipRatio = d.getInRangeOr("clipRatio", s.clipRatio, 1e-6, 0.999);
    if (d.has("valueClip"))
        s.valueClip = d.getInRange("valueClip", 1e-300, 1e300);
    s.entropyCoefficient = d.getInRangeOr("entropyCoefficient", s.entropyCoefficient, 0.0, 1e300);
    s.rolloutSteps = d.getAtLeastOr<int>("rolloutSteps", s.rolloutSteps, 1);
    s.epochs = d.getAtLeastOr<int>("epochs", s.epochs, 1);
    s.minibatches = d.getAtLeastOr<int>("minibatches", s.minibatches, 1);
    if (s.minibatches > s.rolloutSteps)
        throw d.error("minibatches",
                      fmt::format("{} minibatches of a rollout of {} steps: some would be empty",
                                  s.minibatches, s.rolloutSteps));
    s.maxGradNorm = d.getInRangeOr("maxGradNorm", s.maxGradNorm, 0.0, 1e300);
    try {
        s.validate();
    } catch (const InputError& e) {
        throw InputError(d.location(), e.what());
    }
    return s;
}

TrainingPlan readTraining(const Dictionary& d) {
    TrainingPlan t;
    t.episodes = d.getAtLeastOr<long>("episodes", t.episodes, 1);
    t.environments = d.getAtLeastOr<int>("environments", t.environments, 1);
    t.seed = static_cast<std::uint64_t>(d.getOr<long>("seed", 0));
    t.checkpointInterval = d.getAtLeastOr<long>("checkpointInterval", t.checkpointInterval, 1);
    t.evaluationInterval = d.getAtLeastOr<long>("evaluationInterval", t.evaluationInterval, 0);
    t.evaluationEpisodes = d.getAtLeastOr<int>("evaluationEpisodes", t.evaluationEpisodes, 1);
    return t;
}

} // namespace

std::optional<int> parseThreads(const std::string& word) {
    if (word == "auto")
        return std::nullopt;
    int n = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), n);
    if (error != std::errc() || end != word.data() + word.size() || n < 1 || n > WorkerPool::maxThreads)
        throw std::invalid_argument(fmt::format("expected auto or a whole number from 1 to {}, found '{}'",
                                                WorkerPool::maxThreads, word));
    return n;
}

AgentProperties AgentProperties::read(const Dictionary& d) {
    AgentProperties p;
    p.algorithm = d.getChoiceOr("algorithm", p.algorithm, agents().names());
    // Each algorithm's settings block has its name in lower case; another algorithm's block would be ignored.
    for (const std::string& name : agents().names()) {
        const std::string block = lowerCase(name);
        if (name != p.algorithm && d.has(block))
            throw d.error(block, fmt::format("settings of {}, but the algorithm is {}: remove them or set "
                                             "'algorithm: {}'",
                                             name, p.algorithm, name));
    }
    if (const auto state = d.optionalSubDict("state"))
        p.lifter = readLifter(*state, p.stateType);
    if (const auto sac = d.optionalSubDict("sac"))
        p.sac = readSac(*sac);
    if (const auto ppo = d.optionalSubDict("ppo"))
        p.ppo = readPpo(*ppo);
    if (const auto training = d.optionalSubDict("training"))
        p.training = readTraining(*training);
    d.checkAllRead();
    return p;
}

AgentProperties AgentProperties::readFile(const std::filesystem::path& file) {
    return read(Dictionary::readFile(file));
}

const AgentRegistry& agents() {
    static const AgentRegistry registry = [] {
        AgentRegistry r("algorithm");
        r.add("SAC", [](const AgentProperties& p, int stateSize, int actionSize) {
            return std::make_unique<SacAgent>(stateSize, actionSize, p.sac, p.training.seed);
        });
        r.add("PPO", [](const AgentProperties& p, int stateSize, int actionSize) {
            return std::make_unique<PpoAgent>(stateSize, actionSize, p.ppo, p.training.seed);
        });
        return r;
    }();
    return registry;
}

std::unique_ptr<Agent> makeAgent(const AgentProperties& p, int stateSize, int actionSize) {
    return agents().create(p.algorithm, SourceLocation{.key = "algorithm"}, p, stateSize, actionSize);
}

} // namespace dfdrl::rl
