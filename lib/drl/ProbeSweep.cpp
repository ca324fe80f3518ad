#include "drl/ProbeSweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "core/Log.hpp"
#include "core/Timer.hpp"
#include "core/Version.hpp"
#include "drl/DrlTraining.hpp"
#include "drl/FlowControlEnvironment.hpp"
#include "io/AtomicFile.hpp"
#include "io/OutputFolder.hpp"
#include "postProcessing/ForceSummary.hpp"
#include "postProcessing/SensorLayout.hpp"
#include "rl/AgentProperties.hpp"

namespace dfdrl {

namespace fs = std::filesystem;

namespace {

std::string emit(const YAML::Node& node) {
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
}

/// The layouts of one `layouts` item: a list value (theta, N) expands into one layout per value.
std::vector<std::pair<std::string, YAML::Node>> expandLayout(const Dictionary& item) {
    YAML::Node node = YAML::Clone(item.node());
    node.remove("states"); // the sweep's keys, not the layout's
    node.remove("repeats");
    // keys whose value is itself a list, not values to sweep
    const std::set<std::string> listValued{"points", "centre", "wallPatches", "patches", "names"};
    std::string listKey;
    for (const auto& kv : node)
        if (kv.second.IsSequence() && !listValued.count(kv.first.as<std::string>())) {
            if (!listKey.empty())
                throw item.error(kv.first.as<std::string>(), "only one key of a layout may list values");
            listKey = kv.first.as<std::string>();
        }
    std::vector<std::pair<std::string, YAML::Node>> layouts;
    if (listKey.empty()) {
        layouts.emplace_back("", YAML::Clone(node));
        return layouts;
    }
    for (const YAML::Node& value : node[listKey]) {
        YAML::Node one = YAML::Clone(node);
        one[listKey] = YAML::Clone(value);
        layouts.emplace_back(listKey + " " + value.as<std::string>(), one);
    }
    return layouts;
}

/// The `states` of a sweep dictionary or of one of its layout items (`fallback` when absent), checked.
std::vector<std::string> readStates(const Dictionary& d, const std::vector<std::string>& fallback) {
    std::vector<std::string> states = d.getOr<std::vector<std::string>>("states", fallback);
    for (const std::string& s : states)
        if (s != "dynamicFeature" && s != "vanilla")
            throw d.error("states",
                          fmt::format("unknown state '{}'; valid choices are: dynamicFeature, vanilla", s));
    return states;
}

std::string entryName(const std::string& layout, const std::string& parameter, const std::string& state,
                      long seed) {
    std::string p = parameter;
    p.erase(std::remove(p.begin(), p.end(), ' '), p.end());
    return fmt::format("{}{}{}-{}-seed{}", layout, p.empty() ? "" : "-", p,
                       state == "vanilla" ? "vanilla" : "DF", seed);
}

/// The share of an entry's training done: the episodes in its learning curve over those its
/// agentProperties plans (0 before the sub-case exists).
double trainedShare(const fs::path& sub) {
    if (!fs::exists(sub / "constant/agentProperties"))
        return 0.0;
    const long planned = rl::AgentProperties::readFile(sub / "constant/agentProperties").training.episodes;
    const auto done = static_cast<double>(readLearningCurve(sub / "training/learningCurve.dat").rows.size());
    return std::min(1.0, done / static_cast<double>(std::max(1L, planned)));
}

/// Means over the last 10 rows of a learning curve (`sub`/training/learningCurve.dat) and dfEval's drag
/// reduction (its evaluation/ summary).
SweepResult measureResult(const fs::path& sub) {
    const fs::path curve = sub / "training/learningCurve.dat";
    const std::vector<std::vector<double>> rows = readLearningCurve(curve).rows;
    if (rows.empty())
        throw IOError(fmt::format("{}: no episodes in the learning curve", curve.string()));
    const std::size_t n = std::min<std::size_t>(10, rows.size());
    SweepResult r;
    for (std::size_t i = rows.size() - n; i < rows.size(); ++i) {
        r.meanReturn += rows[i][3] / n; // columns: episode environment envSteps return Cd Cl stdCl ...
        r.meanCd += rows[i][4] / n;
        r.stdCl += rows[i][6] / n;
    }
    const fs::path summary = sub / "evaluation/postProcessing/forceCoeffs/summary.dat";
    const std::map<std::string, double> evaluation = readForceSummaryEntries(summary);
    if (!evaluation.contains("dragReduction"))
        throw IOError(fmt::format("{}: dfEval left no dragReduction in its summary", summary.string()));
    r.dragReduction = evaluation.at("dragReduction");
    return r;
}

/// What dfEval measured of an entry's policy, from its results/forceSummary.dat: the lift, and how much the
/// first actuator changes between actions (NaN from a dfEval before the actuators' statistics).
struct EvaluationFigures {
    double meanCl = 0, stdCl = 0;
    double actuationChange = std::numeric_limits<double>::quiet_NaN();
};

EvaluationFigures evaluationFigures(const fs::path& results) {
    const fs::path file = results / "forceSummary.dat";
    const std::map<std::string, double> s = readForceSummaryEntries(file);
    for (const char* key : {"meanCl", "stdCl"})
        if (!s.contains(key))
            throw InputError(
                fmt::format("{}: no {} (dfEval's summary of the entry's policy)", file.string(), key));
    EvaluationFigures f{.meanCl = s.at("meanCl"), .stdCl = s.at("stdCl")};
    // The keys follow ForceSummary::entries(): actions, then meanX, meanAbsX, rmsX, meanAbsChangeX per column
    // X.
    for (const auto& [key, value] : s)
        if (key.starts_with("meanAbsChange")) {
            f.actuationChange =
                value; // the map's order: the first column alphabetically, Qstar_jet1 before jet2
            break;
        }
    return f;
}

fs::path resultsOf(const fs::path& caseDir, const SweepEntry& entry) {
    return caseDir / "sweep" / entry.name / "results";
}

/// `overlay`'s keys laid over `base`: maps merged key by key, any other value replaced.
void layOver(YAML::Node base, const YAML::Node& overlay) {
    for (const auto& kv : overlay) {
        const std::string key = kv.first.as<std::string>();
        if (kv.second.IsMap() && base[key] && base[key].IsMap())
            layOver(base[key], kv.second);
        else
            base[key] = YAML::Clone(kv.second);
    }
}

std::string emitBlock(const YAML::Node& node) {
    YAML::Emitter out;
    out << node;
    return out.c_str();
}

/// The agentProperties of an entry's sub-case: the parent's with the sweep's `agent:` laid over it, then the
/// entry's state, seed and the sweep's environments and episodes.
std::string agentPropertiesOf(const fs::path& parent, const SweepEntry& entry, const SweepPlan& plan) {
    YAML::Node agent = YAML::LoadFile((parent / "constant/agentProperties").string());
    if (!plan.agentOverlay.empty())
        layOver(agent, YAML::Load(plan.agentOverlay));
    agent["state"]["type"] = entry.state;
    if (entry.state == "vanilla") { // keys the vanilla state does not take
        agent["state"].remove("history");
        agent["state"].remove("actionScale");
    }
    agent["training"]["seed"] = entry.seed;
    agent["training"]["environments"] = plan.environments;
    if (plan.episodes > 0)
        agent["training"]["episodes"] = plan.episodes;
    return "# written by probeSweep\n" + emitBlock(agent) + "\n";
}

std::string sensorPropertiesOf(const SweepEntry& entry) {
    return "# written by probeSweep\n" + entry.sensorYaml + "\n";
}

/// The dictionaries an entry's results record (relative to the case), and what the sweep gives each now.
std::vector<std::pair<std::string, std::string>>
expectedSettings(const fs::path& parent, const SweepEntry& entry, const SweepPlan& plan) {
    std::vector<std::pair<std::string, std::string>> files = {
        {"constant/agentProperties", agentPropertiesOf(parent, entry, plan)},
        {"constant/sensorProperties", sensorPropertiesOf(entry)}};
    for (const char* name : {"constant/controlProperties", "constant/transportProperties",
                             "system/controlDict", "system/fvSchemes", "system/fvSolution"})
        if (fs::exists(parent / name)) {
            std::ifstream in(parent / name);
            files.emplace_back(name, std::string(std::istreambuf_iterator<char>(in), {}));
        }
    return files;
}

/// The first place where two YAML documents differ ("sac.learningRate: 0.001 against 0.0003"), or nothing.
std::optional<std::string> firstDifference(const YAML::Node& a, const YAML::Node& b, const std::string& at) {
    const std::string where = at.empty() ? "the top level" : at;
    if (a.Type() != b.Type())
        return fmt::format("{}: {} against {}", where, emit(a), emit(b));
    if (a.IsScalar())
        return a.Scalar() == b.Scalar()
                   ? std::nullopt
                   : std::optional(fmt::format("{}: {} against {}", where, a.Scalar(), b.Scalar()));
    if (a.IsSequence()) {
        if (a.size() != b.size())
            return fmt::format("{}: {} against {}", where, emit(a), emit(b));
        for (std::size_t i = 0; i < a.size(); ++i)
            if (auto d = firstDifference(a[i], b[i], fmt::format("{}[{}]", at, i)))
                return d;
        return std::nullopt;
    }
    if (a.IsMap()) {
        const auto keyPath = [&](const std::string& key) { return at.empty() ? key : at + "." + key; };
        for (const auto& kv : a) {
            const std::string key = kv.first.as<std::string>();
            if (!b[key])
                return fmt::format("{}: {} against nothing", keyPath(key), emit(kv.second));
            if (auto d = firstDifference(kv.second, b[key], keyPath(key)))
                return d;
        }
        for (const auto& kv : b)
            if (!a[kv.first.as<std::string>()])
                return fmt::format("{}: nothing against {}", keyPath(kv.first.as<std::string>()),
                                   emit(kv.second));
    }
    return std::nullopt;
}

/// Refuses (InputError) an entry whose settings (the dictionaries under `settingsRoot`: its results'
/// settings/ or a started sub-case itself) differ from what the sweep gives it now; `what` names it.
void checkSettings(const fs::path& parent, const SweepEntry& entry, const SweepPlan& plan,
                   const fs::path& settingsRoot, const fs::path& what) {
    const auto refuse = [&](const std::string& difference) {
        return InputError(
            fmt::format("sweep entry {} has other settings than the sweep gives it now: {}; remove {} "
                        "to run it again, or restore the settings it ran with",
                        entry.name, difference, what.string()));
    };
    for (const auto& [name, expected] : expectedSettings(parent, entry, plan)) {
        const fs::path recorded = settingsRoot / name;
        if (!fs::exists(recorded))
            throw refuse(fmt::format("there is no {}", recorded.string()));
        if (auto d = firstDifference(YAML::LoadFile(recorded.string()), YAML::Load(expected), ""))
            throw refuse(fmt::format("{}, {} (the entry's value first)", recorded.string(), *d));
    }
}

/// The same for a finished entry's results folder, with the evaluation it ran.
void checkResults(const fs::path& parent, const SweepEntry& entry, const SweepPlan& plan,
                  const fs::path& results) {
    checkSettings(parent, entry, plan, results / "settings", results);
    const fs::path file = results / "result.dat";
    const YAML::Node result = YAML::LoadFile(file.string());
    if (result["evaluationActions"].as<long>(-1) != plan.evaluationActions)
        throw InputError(fmt::format("sweep entry {} has other settings than the sweep gives it now: {}, "
                                     "evaluationActions: {} against {}; remove {} to run it again",
                                     entry.name, file.string(),
                                     result["evaluationActions"].as<std::string>("nothing"),
                                     plan.evaluationActions, results.string()));
}

/// Packs a trained and evaluated sub-case's small results into its results/ folder (made in full
/// beside it, then renamed into place, so a results/ folder is always complete).
void packResults(const fs::path& sub, const SweepEntry& entry, const SweepPlan& plan) {
    const SweepResult r = measureResult(sub);
    const fs::path results = sub / "results", partial = sub / "results.partial";
    fs::remove_all(partial);
    fs::create_directories(partial / "settings");
    const auto take = [&](const fs::path& from, const std::string& to) {
        if (fs::exists(from))
            fs::copy_file(from, partial / to);
    };
    for (const char* name : {"learningCurve.dat", "evaluation.dat", "diagnostics.dat", "policy"})
        take(sub / "training" / name, name);
    take(sub / "evaluation/postProcessing/forceCoeffs/summary.dat", "forceSummary.dat");
    take(sub / "evaluation/postProcessing/forceCoeffs/spectrum/psd.dat", "psd.dat");
    take(sub / "log.dfEval", "log.dfEval");
    for (const char* name :
         {"constant/agentProperties", "constant/sensorProperties", "constant/controlProperties",
          "constant/transportProperties", "system/controlDict", "system/fvSchemes", "system/fvSolution"})
        if (fs::exists(sub / name)) {
            fs::create_directories((partial / "settings" / name).parent_path());
            fs::copy_file(sub / name, partial / "settings" / name);
        }
    writeFileAtomically(
        partial / "result.dat",
        fmt::format("# probeSweep: one finished entry; meanCd, return, stdCl over the last 10 training "
                    "episodes, dragReduction [%] dfEval's\nname: {}\nlayout: {}\nparameter: \"{}\"\n"
                    "state: {}\nseed: {}\nevaluationActions: {}\nmeanCd: {:.9g}\nreturn: {:.9g}\n"
                    "stdCl: {:.9g}\ndragReduction: {:.9g}\nbuild: \"{}\"\n",
                    entry.name, entry.layout, entry.parameter, entry.state, entry.seed,
                    plan.evaluationActions, r.meanCd, r.meanReturn, r.stdCl, r.dragReduction,
                    buildVersion()));
    fs::remove_all(results);
    fs::rename(partial, results);
}

SweepResult readResult(const fs::path& results) {
    const Dictionary d = Dictionary::readFile(results / "result.dat");
    SweepResult r;
    r.meanCd = d.get<double>("meanCd");
    r.meanReturn = d.get<double>("return");
    r.stdCl = d.get<double>("stdCl");
    r.dragReduction = d.get<double>("dragReduction");
    r.build = d.getOr<std::string>("build", "");
    for (const std::string& key : d.keys())
        d.ignore(key);
    return r;
}

void linkInto(const fs::path& target, const fs::path& link) {
    fs::create_directory_symlink(fs::relative(target, link.parent_path()), link);
}

/// The sub-case of `entry` (made once; a re-run keeps it and its training). One whose making was
/// interrupted (it has no agentProperties yet, which is written last) is made again, if probeSweep made it.
fs::path prepareSubCase(const fs::path& parent, const SweepEntry& entry, const SweepPlan& plan,
                        double initialTime) {
    const fs::path sub = parent / "sweep" / entry.name;
    if (fs::exists(sub / "constant/agentProperties"))
        return sub;
    replaceOutputFolder(sub, "probeSweep", "the sweep entry");
    fs::create_directories(sub / "constant");
    fs::copy(parent / "system", sub / "system", fs::copy_options::recursive);
    for (const char* file : {"transportProperties", "controlProperties"})
        fs::copy_file(parent / "constant" / file, sub / "constant" / file,
                      fs::copy_options::overwrite_existing);
    linkInto(parent / "constant/polyMesh", sub / "constant/polyMesh");
    const std::string time = CaseDirectory::timeName(initialTime);
    linkInto(parent / time, sub / time);
    fs::create_directories(sub / "postProcessing");
    for (const auto& function : fs::directory_iterator(parent / "postProcessing"))
        if (function.is_directory() && function.path().filename() != "sensorLayout")
            linkInto(function.path(), sub / "postProcessing" / function.path().filename());
    writeFileAtomically(sub / "constant/sensorProperties", sensorPropertiesOf(entry));

    writeFileAtomically(sub / "constant/agentProperties", agentPropertiesOf(parent, entry, plan));
    return sub;
}

/// probeSweepDict's `agent:` (YAML; "" without one), checked: it may not set what the sweep sets per entry,
/// and the parent's agentProperties with it laid over must be one dfTrain accepts.
std::string readAgentOverlay(const Dictionary& sweep, const Dictionary& parentAgent) {
    const auto overlay = sweep.optionalSubDict("agent");
    if (!overlay)
        return "";
    sweep.ignore("agent");
    struct SweepKey {
        const char *block, *key, *instead;
    };
    for (const SweepKey& k :
         {SweepKey{"state", "type", "states"},
          SweepKey{"training", "seed", "repeats (seeds from agentProperties' training.seed)"},
          SweepKey{"training", "environments", "environments"}, SweepKey{"training", "episodes", "episodes"}})
        if (const YAML::Node block = overlay->node()[k.block]; block && block.IsMap() && block[k.key])
            throw InputError(
                overlay->location(),
                fmt::format("{}.{} is set per entry by the sweep: use its {}", k.block, k.key, k.instead));
    YAML::Node merged = YAML::Clone(parentAgent.node());
    layOver(merged, overlay->node());
    const std::string label = "merged agentProperties";
    try {
        rl::AgentProperties::read(Dictionary::fromString(emitBlock(merged), label));
    } catch (const InputError& e) {
        // the key path names the place; a line of the merged text would point nowhere
        std::string what = e.what();
        if (what.starts_with(label + ":")) {
            std::size_t at = label.size() + 1;
            if (const std::size_t end = what.find_first_not_of("0123456789", at);
                end > at && what[end] == ':')
                at = end + 1;
            what.erase(0, at);
        }
        throw InputError(
            overlay->location(),
            fmt::format("the entries' agentProperties (the case's, with this laid over) would be "
                        "refused: {}",
                        what));
    }
    return emitBlock(overlay->node());
}

} // namespace

SweepPlan SweepPlan::read(const fs::path& caseDir) {
    const Dictionary d = Dictionary::readFile(CaseDirectory(caseDir).system("probeSweepDict"));
    const Dictionary agent = Dictionary::readFile(CaseDirectory(caseDir).constant("agentProperties"));
    long baseSeed = 0;
    if (const auto training = agent.optionalSubDict("training"))
        baseSeed = training->getOr<long>("seed", 0);
    for (const std::string& key : agent.keys())
        agent.ignore(key);

    SweepPlan plan;
    plan.agentOverlay = readAgentOverlay(d, agent);
    plan.parallel = d.getAtLeastOr<int>("parallel", plan.parallel, 1);
    plan.environments = d.getAtLeastOr<int>("environments", plan.environments, 1);
    plan.episodes = d.getOr<long>("episodes", 0);
    plan.evaluationActions = d.getOr<long>("evaluationActions", 0);
    const int repeats = d.getAtLeastOr<int>("repeats", 1, 1);
    const std::vector<std::string> states = readStates(d, {"dynamicFeature"});
    for (const Dictionary& item : d.dictList("layouts")) {
        // an item may narrow the sweep's states and repeats for its own layouts
        const std::vector<std::string> itemStates = readStates(item, states);
        const int itemRepeats = item.getAtLeastOr<int>("repeats", repeats, 1);
        for (const auto& [parameter, node] : expandLayout(item)) {
            const std::string yaml = emit(node);
            try { // checked as constant/sensorProperties would be
                const Dictionary one = Dictionary::fromString(yaml, item.file());
                SensorLayout::read(one);
                one.checkAllRead();
            } catch (const InputError& e) {
                throw InputError(item.location(), e.what());
            }
            for (const std::string& state : itemStates)
                for (int r = 0; r < itemRepeats; ++r) {
                    SweepEntry e;
                    e.layout = node["layout"].as<std::string>();
                    e.parameter = parameter;
                    e.sensorYaml = yaml;
                    e.state = state;
                    e.seed = baseSeed + r;
                    e.name = entryName(e.layout, parameter, state, e.seed);
                    for (const SweepEntry& other : plan.entries)
                        if (other.name == e.name)
                            throw InputError(
                                item.location(),
                                fmt::format("this layout gives the entry {} a second time", e.name));
                    plan.entries.push_back(e);
                }
        }
        for (const std::string& key : item.keys())
            item.ignore(key);
    }
    d.checkAllRead();
    return plan;
}

EntryStatus entryStatus(const fs::path& caseDir, const SweepEntry& entry) {
    if (fs::exists(resultsOf(caseDir, entry) / "result.dat"))
        return EntryStatus::finished;
    return fs::exists(caseDir / "sweep" / entry.name / "constant/agentProperties") ? EntryStatus::started
                                                                                   : EntryStatus::toRun;
}

const char* toString(EntryStatus status) {
    switch (status) {
    case EntryStatus::finished:
        return "finished";
    case EntryStatus::started:
        return "started";
    case EntryStatus::toRun:
        break;
    }
    return "to run";
}

const SweepEntry& findEntry(const SweepPlan& plan, const std::string& name) {
    std::string names;
    for (const SweepEntry& e : plan.entries) {
        if (e.name == name)
            return e;
        names += (names.empty() ? "" : ", ") + e.name;
    }
    throw InputError(
        fmt::format("no sweep entry '{}' in system/probeSweepDict; its entries are: {}", name, names));
}

std::size_t writeSweepSummary(const fs::path& caseDir, const SweepPlan& plan) {
    std::string text =
        "# probeSweep summary: over the last 10 training episodes meanCd, return, stdCl; then "
        "dfEval's drag reduction [%], mean and std of C_L, and the mean |change| between actions of "
        "its first actuator (Qstar_jet1 for the jets; nan if its summary predates it)\n"
        "# name\tlayout\tparameter\tstate\tseed\tmeanCd\treturn\tstdCl\tdragReduction"
        "\tevaluationMeanCl\tevaluationStdCl\tactuationChange\n";
    std::size_t rows = 0;
    std::map<std::string, std::vector<std::string>> builds; // build → entries
    for (const SweepEntry& e : plan.entries) {
        const fs::path results = resultsOf(caseDir, e);
        if (!fs::exists(results / "result.dat"))
            continue;
        checkResults(caseDir, e, plan, results);
        const SweepResult r = readResult(results);
        builds[r.build.empty() ? "unrecorded" : r.build].push_back(e.name);
        const EvaluationFigures f = evaluationFigures(results);
        text +=
            fmt::format("{}\t{}\t{}\t{}\t{}\t{:.6g}\t{:.6g}\t{:.6g}\t{:.4g}\t{:.6g}\t{:.6g}\t{:.6g}\n",
                        e.name, e.layout, e.parameter.empty() ? "-" : e.parameter, e.state, e.seed, r.meanCd,
                        r.meanReturn, r.stdCl, r.dragReduction, f.meanCl, f.stdCl, f.actuationChange);
        ++rows;
    }
    writeFileAtomically(caseDir / "sweep/summary.dat", text);
    // The settings check cannot see a change of the code; the builds can only be reported.
    if (builds.size() > 1) {
        std::string list;
        for (const auto& [build, names] : builds)
            list += fmt::format("\n  {}: {}", build, fmt::join(names, ", "));
        log::warning("probeSweep: the summary's entries were run by {} builds:{}", builds.size(), list);
    }
    return rows;
}

std::vector<std::string> unplannedResults(const fs::path& caseDir, const SweepPlan& plan) {
    std::vector<std::string> names;
    if (!fs::is_directory(caseDir / "sweep"))
        return names;
    for (const auto& dir : fs::directory_iterator(caseDir / "sweep")) {
        const std::string name = dir.path().filename().string();
        if (fs::exists(dir.path() / "results/result.dat") &&
            std::none_of(plan.entries.begin(), plan.entries.end(),
                         [&](const SweepEntry& e) { return e.name == name; }))
            names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

int runProbeSweep(const fs::path& caseDir, const SweepPlan& plan, const std::vector<std::size_t>& entries,
                  const fs::path& binDir, std::optional<int> updateThreads) {
    const auto [env, actuation] = readEnvironmentProperties(caseDir);
    const double initialTime = env.initialTime ? *env.initialTime : CaseDirectory(caseDir).latestTime();
    const fs::path sweepDir = caseDir / "sweep";
    fs::create_directories(sweepDir);

    // Before hours of training, not after: every finished entry (the summary tabulates them all) and
    // every started one to run must still match the sweep.
    for (const SweepEntry& e : plan.entries)
        if (entryStatus(caseDir, e) == EntryStatus::finished)
            checkResults(caseDir, e, plan, resultsOf(caseDir, e));
    std::vector<std::size_t> todo;
    for (std::size_t i : entries) {
        const SweepEntry& e = plan.entries[i];
        // An entry an earlier probeSweep finished before results/ folders existed: pack it now.
        if (entryStatus(caseDir, e) != EntryStatus::finished &&
            fs::exists(sweepDir / e.name / "result.dat")) {
            packResults(sweepDir / e.name, e, plan);
            checkResults(caseDir, e, plan, resultsOf(caseDir, e));
        }
        const EntryStatus status = entryStatus(caseDir, e);
        if (status == EntryStatus::started)
            checkSettings(caseDir, e, plan, sweepDir / e.name, sweepDir / e.name);
        if (status != EntryStatus::finished)
            todo.push_back(i);
    }
    // Agent threads beyond the cores would slow the trainings that update at the same time.
    std::optional<int> threads = updateThreads;
    const int atOnce = static_cast<int>(std::min<std::size_t>(plan.parallel, todo.size()));
    if (!threads && atOnce > 1)
        threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / atOnce);
    log::info("probeSweep: {} entries, {} finished before, {} to run, {} at a time{}", entries.size(),
              entries.size() - todo.size(), todo.size(), plan.parallel,
              threads ? fmt::format(", {} thread(s) per agent update", *threads) : "");
    std::mutex mutex;
    std::atomic<std::size_t> next{0};
    int finished = 0;
    std::string failure;
    const double start = wallTime();
    // The ETA counts work in episodes, so that entries trained side by side (or resumed) count by
    // the share still to run, not as whole entries.
    const auto sharesNow = [&] {
        std::vector<double> share;
        for (std::size_t i : todo)
            share.push_back(trainedShare(sweepDir / plan.entries[i].name));
        return share;
    };
    const std::vector<double> shareAtStart = sharesNow();
    const auto eta = [&] { // under the mutex
        const std::vector<double> share = sharesNow();
        double done = 0.0, left = 0.0;
        for (std::size_t k = 0; k < share.size(); ++k) {
            done += share[k] - shareAtStart[k];
            left += 1.0 - share[k];
        }
        return done > 0.0 ? formatDuration((wallTime() - start) * left / done) : std::string("-");
    };
    const auto worker = [&] {
        for (std::size_t k; (k = next++) < todo.size();) {
            const SweepEntry& entry = plan.entries[todo[k]];
            fs::path sub;
            {
                std::lock_guard lock(mutex);
                if (!failure.empty())
                    return;
                try {
                    sub = prepareSubCase(caseDir, entry, plan, initialTime);
                } catch (const Error& e) { // stops the other workers instead of terminating in this thread
                    failure = e.what();
                    return;
                }
            }
            const bool resume = fs::exists(sub / "training/checkpoint");
            // A resumed training appends to its log, as runApplication does: the log of the earlier part
            // stays.
            const std::string train =
                fmt::format("'{}' -case '{}' {} {} {} '{}' 2>&1", (binDir / "dfTrain").string(), sub.string(),
                            resume ? "-resume" : "", threads ? fmt::format("-threads {}", *threads) : "",
                            resume ? ">>" : ">", (sub / "log.dfTrain").string());
            const std::string eval = fmt::format(
                "'{}' -case '{}' {} > '{}' 2>&1", (binDir / "dfEval").string(), sub.string(),
                plan.evaluationActions > 0 ? fmt::format("-actions {}", plan.evaluationActions) : "",
                (sub / "log.dfEval").string());
            const double t0 = wallTime();
            const bool ok = std::system(train.c_str()) == 0 && std::system(eval.c_str()) == 0;
            std::lock_guard lock(mutex);
            if (!ok) {
                failure = fmt::format("entry {} failed: see {} and {}", entry.name,
                                      (sub / "log.dfTrain").string(), (sub / "log.dfEval").string());
                return;
            }
            SweepResult r;
            try {
                packResults(sub, entry, plan);
                writeSweepSummary(caseDir, plan);
                r = readResult(sub / "results");
            } catch (const Error& e) {
                failure = e.what();
                return;
            }
            ++finished;
            log::info(
                "[{}/{}] {}: drag reduction {:.2f} %, last-10 mean Cd {:.4f}, std Cl {:.3f} ({}{})  ETA {}",
                finished, todo.size(), entry.name, r.dragReduction, r.meanCd, r.stdCl,
                formatDuration(wallTime() - t0), resume ? ", resumed" : "", eta());
        }
    };
    std::vector<std::thread> workers;
    for (int i = 0; i < plan.parallel; ++i)
        workers.emplace_back(worker);
    for (std::thread& w : workers)
        w.join();
    writeSweepSummary(caseDir, plan);
    if (!failure.empty())
        throw Error(failure);
    log::info("summary: {}", (sweepDir / "summary.dat").string());
    return finished;
}

} // namespace dfdrl
