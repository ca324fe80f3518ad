#include "control/PolicyEvaluation.hpp"

#include <fstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/AtomicFile.hpp"
#include "io/OutputFolder.hpp"

namespace dfdrl {

namespace {

void rewriteYaml(const std::filesystem::path& file, const std::string& note, const std::function<void(YAML::Node&)>& edit) {
    YAML::Node node = YAML::LoadFile(file.string());
    edit(node);
    YAML::Emitter out;
    out << node;
    writeFileAtomically(file, "# " + note + "\n" + out.c_str() + "\n");
}

} // namespace

EvaluationCase prepareEvaluationCase(const std::filesystem::path& caseDir, const EvaluationPlan& plan) {
    namespace fs = std::filesystem;
    const auto [env, actuation] = readEnvironmentProperties(caseDir);
    const CaseDirectory source(caseDir);
    EvaluationCase result;
    result.startTime = env.initialTime ? *env.initialTime : source.latestTime();
    const long actions = plan.actions > 0 ? plan.actions : env.actionsPerEpisode;
    result.endTime = result.startTime + static_cast<double>(actions) * actuation.actionInterval;
    if (!fs::exists(plan.policy))
        throw IOError(fmt::format("there is no policy file '{}' (dfTrain writes training/policy)", plan.policy.string()));

    result.dir = plan.output;
    checkOutputFolderPlace(result.dir, caseDir, "-output");
    if (pathIsWithin(plan.policy, result.dir))
        throw InputError(fmt::format("-output '{}' holds the policy '{}': refusing to replace it",
                                     result.dir.string(), plan.policy.string()));
    replaceOutputFolder(result.dir, "dfEval", "-output");
    fs::copy(source.root() / "system", result.dir / "system", fs::copy_options::recursive);
    fs::copy(source.root() / "constant", result.dir / "constant", fs::copy_options::recursive);
    const std::string timeName = CaseDirectory::timeName(result.startTime, 8);
    fs::copy(source.root() / timeName, result.dir / timeName, fs::copy_options::recursive);
    // The uncontrolled run's time averages (fieldAverage) stay behind: the controlled run averages afresh.
    fs::remove_all(result.dir / timeName / "uniform/functionObjects");
    if (fs::is_directory(result.dir / timeName / "uniform") && fs::is_empty(result.dir / timeName / "uniform"))
        fs::remove(result.dir / timeName / "uniform");
    std::vector<fs::path> means; // collected first: removing while iterating may skip entries
    for (const auto& entry : fs::directory_iterator(result.dir / timeName)) {
        const std::string file = entry.path().filename().string();
        if (entry.is_regular_file() && file.size() > 4 && file.ends_with("Mean"))
            means.push_back(entry.path());
    }
    for (const fs::path& file : means)
        fs::remove(file);

    const std::string note = fmt::format("written by dfEval from {}", fs::absolute(caseDir).string());
    const double writeInterval = plan.writeInterval > 0 ? plan.writeInterval : result.endTime - result.startTime;
    rewriteYaml(result.dir / "system/controlDict", note, [&](YAML::Node& d) {
        d["startFrom"] = "startTime";
        d["startTime"] = result.startTime;
        d["endTime"] = result.endTime;
        d["writeInterval"] = writeInterval;
    });
    rewriteYaml(result.dir / "constant/controlProperties", note, [&](YAML::Node& d) {
        YAML::Node controller;
        controller["type"] = "policy";
        controller["file"] = fs::absolute(plan.policy).string();
        d["controller"] = controller;
    });
    return result;
}

} // namespace dfdrl
