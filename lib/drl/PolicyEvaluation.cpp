#include "drl/PolicyEvaluation.hpp"

#include <fstream>

#include <yaml-cpp/yaml.h>

#include "io/AtomicFile.hpp"
#include "io/OutputFolder.hpp"
#include "postProcessing/FieldAverage.hpp"

namespace dfdrl {

namespace {

void rewriteYaml(const std::filesystem::path& file, const std::string& note,
                 const std::function<void(YAML::Node&)>& edit) {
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
        throw IOError(fmt::format("there is no policy file '{}' (dfTrain writes training/policy)",
                                  plan.policy.string()));

    result.dir = plan.output;
    result.plantReference = source.root() / CaseDirectory::timeName(source.times().front(), 8);
    checkOutputFolderPlace(result.dir, caseDir, "-output");
    if (pathIsWithin(plan.policy, result.dir))
        throw InputError(fmt::format("-output '{}' holds the policy '{}': refusing to replace it",
                                     result.dir.string(), plan.policy.string()));
    replaceOutputFolder(result.dir, "dfEval", "-output");
    fs::copy(source.root() / "system", result.dir / "system", fs::copy_options::recursive);
    fs::copy(source.root() / "constant", result.dir / "constant", fs::copy_options::recursive);
    const std::string timeName = CaseDirectory::timeName(result.startTime, 8);
    fs::copy(source.root() / timeName, result.dir / timeName, fs::copy_options::recursive);
    FieldAverage::removeFrom(result.dir / timeName); // the controlled run averages afresh

    const std::string note = fmt::format("written by dfEval from {}", fs::absolute(caseDir).string());
    const double writeInterval =
        plan.writeInterval > 0 ? plan.writeInterval : result.endTime - result.startTime;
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
