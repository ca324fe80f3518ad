// policyExport: writes a trained policy in a form other frameworks load (rl/PolicyExport.hpp,
// docs/python.md): NAME.json (architecture, state lifting, statistics) and NAME.npz (weights).
//
//   policyExport [-case DIR] [-policy FILE] [-output NAME.json]
//
// dfEval -policy NAME.json runs the export as it runs the policy file, bit for bit.
#include "rl/PolicyExport.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    const std::vector<ApplicationOption> options = {
        {"policy", true, "policy file (default: DIR/training/policy)"},
        {"output", true,
         "the description to write, NAME.json, with its weights NAME.npz beside it "
         "(default: DIR/training/policy.json)"},
    };
    return runApplication(
        argc, argv, "policyExport", "Writes a policy as JSON and NumPy arrays, for other frameworks.",
        options, [](const ApplicationArgs& args) {
            const std::filesystem::path policy =
                args.get("policy", (args.caseDir / "training/policy").string());
            const std::filesystem::path output =
                args.get("output", (args.caseDir / "training/policy.json").string());
            if (!rl::isExportedPolicy(output))
                throw InputError(
                    fmt::format("-output '{}': the description's name must end in .json", output.string()));
            const rl::Policy p = rl::readPolicy(policy);
            rl::exportPolicy(p, output);
            std::filesystem::path weights = output;
            weights.replace_extension(".npz");
            log::info("{}: {}", policy.string(), p.lifter.describe());
            log::info("wrote {} and {}", output.string(), weights.string());
            return 0;
        });
}
