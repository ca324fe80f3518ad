// probeSweep: the paper's sensor-placement study: one training and evaluation per sensor layout
// (and state kind and seed) of system/probeSweepDict, side by side, with a summary table.
//
//   probeSweep [-case DIR]
//
// Sub-cases in DIR/sweep/<entry>/ share the parent's mesh and stored state; a re-run skips the
// finished entries and resumes the interrupted ones (lib/control/ProbeSweep.hpp, docs/training.md).
#include <filesystem>

#include "control/ProbeSweep.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(argc, argv, "probeSweep", "Trains and evaluates an agent for every sensor layout of a sweep.",
                          {}, [](const ApplicationArgs& args) {
        const SweepPlan plan = SweepPlan::read(args.caseDir);
        for (const SweepEntry& e : plan.entries)
            log::info("  {}", e.name);
        // dfTrain and dfEval are installed beside this program.
        const std::filesystem::path binDir = std::filesystem::canonical("/proc/self/exe").parent_path();
        runProbeSweep(args.caseDir, plan, binDir);
        return 0;
    });
}
