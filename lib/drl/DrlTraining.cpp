#include "drl/DrlTraining.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>

#include "core/Log.hpp"
#include "core/Timer.hpp"
#include "io/AtomicFile.hpp"
#include "rl/Checkpoint.hpp"

namespace dfdrl {

namespace {

const char* oneBasedMark = "# episodes : counted from 1";
const std::string curveHeader =
    std::string("# DF-DRL training (dfTrain): one row per episode\n") + oneBasedMark + "\n" +
    "# dragReduction = 100 (1 - Cd / Cd_baseline); stdCl from the time steps of the episode\n"
    "# episode\tenvironment\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime\n";

const std::string evaluationHeader =
    std::string(
        "# DF-DRL training (dfTrain): deterministic evaluations (tanh of the mean action, frozen statistics, "
        "no\n"
        "# learning) after every evaluationInterval episodes; means over the evaluation's episodes\n") +
    oneBasedMark + "\n" + "# episodes\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime\n";

std::string diagnosticsHeader(const rl::Agent& agent) {
    return fmt::format(
        "# DF-DRL training (dfTrain): {} diagnostics, one row per episode that updated the agent:\n"
        "# means over its steps' updates; docs/rl.md says what they are\n"
        "{}\n# episode\tenvironment\tenvSteps\tupdates\t{}\n",
        agent.algorithm(), oneBasedMark, fmt::join(agent.diagnosticNames(), "\t"));
}

/// The mean C_D, C_L, std C_L, mean |C_L| and the drag reduction of an episode's info means.
struct EpisodeForces {
    double cd, cl, stdCl, absCl, dragReduction;
};
EpisodeForces episodeForces(const std::map<std::string, double>& means, double baselineDrag) {
    const double cd = means.at("Cd"), cl = means.at("Cl");
    return {cd, cl, std::sqrt(std::max(0.0, means.at("ClSquared") - cl * cl)), means.at("ClAbs"),
            100.0 * (1.0 - cd / baselineDrag)};
}

/// The episode count a training from `done` episodes ends with, going as DrlTraining::run and
/// rl::train do: to each checkpoint in whole rounds of `environments`.
long plannedEpisodes(long done, const rl::TrainingPlan& t) {
    while (done < t.episodes) {
        const long next = std::min(t.episodes, (done / t.checkpointInterval + 1) * t.checkpointInterval);
        done += (next - done + t.environments - 1) / t.environments * t.environments;
    }
    return done;
}

} // namespace

LearningCurve readLearningCurve(const std::filesystem::path& file, std::size_t columns) {
    LearningCurve curve;
    std::ifstream in(file);
    bool oneBased = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(oneBasedMark, 0) == 0)
            oneBased = true;
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        std::vector<double> values;
        for (double v; row >> v;)
            values.push_back(v);
        if (values.size() < columns) // the last row of a training killed while writing it
            continue;
        if (!oneBased) { // a file of an earlier version: its episodes counted from 0
            values[0] += 1;
            line = fmt::format("{}{}", static_cast<long>(values[0]), line.substr(line.find('\t')));
        }
        curve.lines.push_back(line);
        curve.rows.push_back(std::move(values));
    }
    return curve;
}

int updateThreadsOption(const std::string& value) {
    try {
        return rl::parseThreads(value).value_or(rl::SacSettings{}.updateThreads());
    } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("option -threads: {}", e.what()));
    }
}

DrlTraining::DrlTraining(const std::filesystem::path& caseDir, bool resume, std::optional<int> updateThreads)
    : case_(caseDir), output_(caseDir / "training"),
      properties_(rl::AgentProperties::readFile(CaseDirectory(caseDir).constant("agentProperties"))) {
    // A fresh start would replace the checkpoint, the policy and the learning curve of that training.
    if (!resume && std::filesystem::exists(output_ / "checkpoint"))
        throw InputError(
            fmt::format("'{}' holds a training: dfTrain -resume continues it; to train afresh, move or "
                        "remove '{}' first",
                        output_.string(), output_.string()));
    if (updateThreads)
        properties_.sac.threads = updateThreads;
    const auto [envSettings, actuation] = readEnvironmentProperties(caseDir);
    for (int i = 0; i < properties_.training.environments; ++i)
        environments_.push_back(std::make_unique<FlowControlEnvironment>(caseDir, envSettings, actuation));
    const FlowControlEnvironment& env = *environments_.front();
    lifter_ = std::make_unique<rl::StateLifter>(env.observationSize(), env.actionSize(), properties_.lifter);
    try {
        agent_ = rl::makeAgent(properties_, lifter_->stateSize(), env.actionSize());
    } catch (const std::bad_alloc&) {
        throw InputError(
            fmt::format("{}: out of memory creating the {} agent for states of {} values (for SAC: "
                        "sac.bufferSize {} transitions of them)",
                        CaseDirectory(case_).constant("agentProperties").string(), properties_.algorithm,
                        lifter_->stateSize(), properties_.sac.bufferSize));
    }
    std::filesystem::create_directories(output_);
    if (resume) {
        const std::filesystem::path checkpoint = output_ / "checkpoint";
        if (!std::filesystem::exists(checkpoint))
            throw IOError(fmt::format("cannot resume: there is no checkpoint '{}'", checkpoint.string()));
        checkSetupForResume();
        rl::readCheckpoint(checkpoint, *agent_, *lifter_);
    }
    planned_ = plannedEpisodes(agent_->counters().episodes, properties_.training);
    const long done = resume ? agent_->counters().episodes : 0;
    // Rows after the checkpoint are run again: keep the others (episodes count from 1, and an evaluation
    // after n episodes has n in its first column).
    const auto curve = startTable(curve_, "learningCurve.dat", curveHeader, done + 1, 10);
    wallOffset_ = curve.empty() ? 0.0 : curve.back().back();
    startTable(diagnostics_, "diagnostics.dat", diagnosticsHeader(*agent_), done + 1,
               4 + agent_->diagnosticNames().size());
    for (const std::vector<double>& row :
         startTable(evaluation_, "evaluation.dat", evaluationHeader, done + 1, 9))
        bestReturn_ = std::max(bestReturn_.value_or(row[2]), row[2]);
}

std::vector<std::vector<double>> DrlTraining::startTable(std::ofstream& out, const std::string& name,
                                                         const std::string& header, long before,
                                                         std::size_t columns) const {
    const std::filesystem::path file = output_ / name;
    std::string kept = header;
    std::vector<std::vector<double>> keptRows;
    const LearningCurve table = readLearningCurve(file, columns);
    for (std::size_t i = 0; i < table.rows.size(); ++i)
        if (static_cast<long>(table.rows[i][0]) < before) {
            kept += table.lines[i] + "\n";
            keptRows.push_back(table.rows[i]);
        }
    writeFileAtomically(file, kept);
    out.open(file, std::ios::app);
    if (!out)
        throw IOError(fmt::format("cannot write '{}'", file.string()));
    return keptRows;
}

std::vector<std::string> DrlTraining::describe() const {
    std::vector<std::string> lines = environments_.front()->describe();
    lines.push_back(fmt::format("agent       : {} on the {} state ({}), {}", properties_.algorithm,
                                properties_.stateType, lifter_->describe(), agent_->describe()));
    const rl::TrainingPlan& t = properties_.training;
    lines.push_back(fmt::format(
        "training    : {} episodes{} ({} done), {} environments side by side, seed {}, "
        "checkpoint every {}, {}",
        planned_,
        planned_ == t.episodes
            ? ""
            : fmt::format(" (episodes: {} rounded up to whole rounds of the environments)", t.episodes),
        agent_->counters().episodes, t.environments, t.seed, t.checkpointInterval,
        t.evaluationInterval > 0
            ? fmt::format("{} deterministic episode(s) every {}", t.evaluationEpisodes, t.evaluationInterval)
            : std::string("no evaluations")));
    lines.push_back(fmt::format("output      : {}", output_.string()));
    return lines;
}

std::string DrlTraining::setupRecord() const {
    std::string record = fmt::format("environments {}\n", properties_.training.environments);
    for (const Sensor& sensor : environments_.front()->sensors().sensors())
        record += "sensor " + dfdrl::describe(sensor) + "\n";
    const ActuationSettings& actuation = environments_.front()->actuation();
    for (const ActuatorSettings& a : actuation.actuators)
        record += fmt::format("actuator {} signal {} maxAmplitude {} smoothing {}\n", a.name, a.signal,
                              a.maxAmplitude, a.smoothing);
    record += fmt::format("actionInterval {}\n", actuation.actionInterval);
    return record;
}

namespace {

bool isActuationLine(const std::string& line) {
    return line.rfind("actuator ", 0) == 0 || line.rfind("actionInterval ", 0) == 0;
}

std::vector<std::string> linesOf(std::istream& in) {
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

} // namespace

void DrlTraining::checkSetupForResume() const {
    // The checkpoint's sizes are checked when it is read, but the same sizes can hide other
    // sensors, and other environments draw other episodes: the run would not be the one resumed.
    const std::filesystem::path file = output_ / "checkpoint.setup";
    if (!std::filesystem::exists(file)) {
        log::warning(
            "{} is missing (a checkpoint of an older version?): the environments and sensors cannot be "
            "checked against the checkpoint's",
            file.string());
        return;
    }
    std::ifstream in(file);
    std::istringstream nowStream(setupRecord());
    const std::vector<std::string> was = linesOf(in);
    std::vector<std::string> now = linesOf(nowStream);
    if (std::none_of(was.begin(), was.end(), isActuationLine)) {
        // Records before the actuators list held no actuation: what they can check, they check.
        log::warning(
            "{} records no actuators (a checkpoint of an older version?): the actuators cannot be checked "
            "against the checkpoint's",
            file.string());
        now.erase(std::remove_if(now.begin(), now.end(), isActuationLine), now.end());
    }
    for (std::size_t i = 0; i < std::max(was.size(), now.size()); ++i) {
        const bool more = i < was.size(), moreNow = i < now.size();
        if (more && moreNow && was[i] == now[i])
            continue;
        const std::string& line = more ? was[i] : now[i];
        const CaseDirectory cd(case_);
        const auto [dictionary, what] =
            line.rfind("environments", 0) == 0
                ? std::pair{cd.constant("agentProperties"), "changed training.environments"}
            : isActuationLine(line) ? std::pair{cd.constant("controlProperties"), "changed the actuators"}
                                    : std::pair{cd.constant("sensorProperties"), "changed the sensors"};
        throw InputError(
            fmt::format("cannot resume: {} {} since the checkpoint was written ({}): it was '{}', it is "
                        "'{}'",
                        dictionary.string(), what, file.string(), more ? was[i] : "(nothing)",
                        moreNow ? now[i] : "(nothing)"));
    }
}

void DrlTraining::writeCheckpointAndPolicy() const {
    writeFileAtomically(output_ / "checkpoint.setup", setupRecord());
    rl::writeCheckpoint(output_ / "checkpoint", *agent_, *lifter_);
    writePolicy("policy");
}

void DrlTraining::writePolicy(const std::string& name) const {
    rl::StateLifter frozen = *lifter_;
    frozen.setFrozen(true);
    frozen.setStreams(1);
    rl::writePolicy(output_ / name, agent_->actor(), frozen);
}

void DrlTraining::record(const rl::EpisodeSummary& e) {
    if (e.environment == 0) { // the round's times, once
        throughput_.environmentSeconds += e.environmentSeconds;
        throughput_.agentSeconds += e.agentSeconds;
    }
    const EpisodeForces f = episodeForces(e.infoMeans, environments_.front()->baselineDrag());
    const double wall = wallOffset_ + wallTime() - wallStart_;
    curve_ << fmt::format("{}\t{}\t{}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.6g}\t{:.1f}\n",
                          e.episode + 1, e.environment, e.envSteps, e.episodeReturn, f.cd, f.cl, f.stdCl,
                          f.absCl, f.dragReduction, wall);
    curve_.flush();
    if (!curve_)
        throw IOError(systemError(output_ / "learningCurve.dat", "write failed"));
    if (e.updates > 0) {
        diagnostics_ << fmt::format("{}\t{}\t{}\t{}\t{:.8g}\n", e.episode + 1, e.environment, e.envSteps,
                                    e.updates, fmt::join(e.updateMeans, "\t"));
        diagnostics_.flush();
        if (!diagnostics_)
            throw IOError(systemError(output_ / "diagnostics.dat", "write failed"));
    }
    // A round's episodes end together: count whole rounds for the rate.
    const long n = properties_.training.environments, done = e.episode + 1, total = planned_;
    const long roundsDone = (e.episode - firstEpisode_) / n + 1;
    const double perEpisode = (wallTime() - wallStart_) / static_cast<double>(roundsDone * n);
    log::info(
        "episode {:>4}/{} env {}  return {:+8.3f}  Cd {:.4f} (drag {:+.1f} %)  std Cl {:.3f}  |Cl| {:.3f}  "
        "{:.1f} s/episode  ETA {}",
        done, total, e.environment, e.episodeReturn, f.cd, -f.dragReduction, f.stdCl, f.absCl, perEpisode,
        formatDuration(perEpisode * static_cast<double>(total - done)));
}

void DrlTraining::evaluate() {
    // The same episodes every time, with seeds apart from the training's (the flow's start is the stored
    // state anyway).
    const std::uint64_t seed =
        rl::deriveSeed(properties_.training.seed, std::numeric_limits<std::uint64_t>::max());
    const std::vector<rl::EpisodeSummary> episodes = rl::evaluateEpisodes(
        agent_->actor(), *environments_.front(), *lifter_, properties_.training.evaluationEpisodes, seed);
    const double baseline = environments_.front()->baselineDrag();
    double ret = 0.0;
    EpisodeForces mean{0, 0, 0, 0, 0};
    for (const rl::EpisodeSummary& e : episodes) {
        const EpisodeForces f = episodeForces(e.infoMeans, baseline);
        ret += e.episodeReturn / double(episodes.size());
        for (auto [sum, value] : {std::pair{&mean.cd, f.cd},
                                  {&mean.cl, f.cl},
                                  {&mean.stdCl, f.stdCl},
                                  {&mean.absCl, f.absCl},
                                  {&mean.dragReduction, f.dragReduction}})
            *sum += value / double(episodes.size());
    }
    const rl::Agent::Counters& c = agent_->counters();
    evaluation_ << fmt::format("{}\t{}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.6g}\t{:.1f}\n", c.episodes,
                               c.envSteps, ret, mean.cd, mean.cl, mean.stdCl, mean.absCl, mean.dragReduction,
                               wallOffset_ + wallTime() - wallStart_);
    evaluation_.flush();
    if (!evaluation_)
        throw IOError(systemError(output_ / "evaluation.dat", "write failed"));
    // The best deterministic policy so far is kept (as Stable-Baselines3's EvalCallback keeps best_model):
    // a training's last policy need not be its best.
    const bool best = !bestReturn_ || ret > *bestReturn_;
    if (best) {
        bestReturn_ = ret;
        writePolicy("policy.best");
    }
    log::info("evaluation after {} episodes ({} deterministic): return {:+8.3f}  Cd {:.4f} (drag {:+.1f} %)  "
              "std Cl {:.3f}{}",
              c.episodes, episodes.size(), ret, mean.cd, -mean.dragReduction, mean.stdCl,
              best ? "  (best so far: policy.best)" : "");
}

long DrlTraining::run() {
    wallStart_ = wallTime();
    firstEpisode_ = agent_->counters().episodes;
    const long target = properties_.training.episodes;
    const long first = agent_->counters().episodes;
    const rl::Agent::Counters before = agent_->counters();
    std::vector<rl::Environment*> envs;
    for (auto& e : environments_)
        envs.push_back(e.get());
    const long every = properties_.training.checkpointInterval;
    const long evaluateEvery = properties_.training.evaluationInterval;
    const auto nextMultiple = [](long n, long k) { return (n / k + 1) * k; };
    while (agent_->counters().episodes < target) {
        // One call per checkpoint or evaluation interval, so that both fall between rounds.
        const long done = agent_->counters().episodes;
        long next = std::min(target, nextMultiple(done, every));
        if (evaluateEvery > 0)
            next = std::min(next, nextMultiple(done, evaluateEvery));
        rl::train(*agent_, envs, *lifter_, {.maxEpisodes = next, .seed = properties_.training.seed},
                  [&](const rl::EpisodeSummary& e) { record(e); });
        const long now = agent_->counters().episodes;
        // Evaluate before the checkpoint: a run killed in between evaluates again after resuming.
        if (evaluateEvery > 0 && now / evaluateEvery > done / evaluateEvery)
            evaluate();
        if (now / every > done / every || now >= target) {
            writeCheckpointAndPolicy();
            log::info("checkpoint after {} episodes: {}", now, (output_ / "checkpoint").string());
        }
    }
    throughput_.envSteps = agent_->counters().envSteps - before.envSteps;
    throughput_.updates = agent_->counters().updates - before.updates;
    return agent_->counters().episodes - first;
}

} // namespace dfdrl
