// probeSweep: the paper's sensor-placement study: one training and evaluation per sensor layout
// (and state kind and seed) of system/probeSweepDict, side by side, with a summary table.
//
//   probeSweep [-case DIR]                 every unfinished entry here, `parallel` at a time
//   probeSweep [-case DIR] -list           the entries, one per line: number, name, status
//   probeSweep [-case DIR] -entry NAME|K   one entry (a job-array task, another machine)
//   probeSweep [-case DIR] -collect        sweep/summary.dat from the entries' results/ folders
//   -threads N|auto                        threads per SAC update of each training (dfTrain -threads;
//                                          default: the cores shared among the trainings at once)
//
// Sub-cases in DIR/sweep/<entry>/ share the parent's mesh and stored state; a re-run skips the
// finished entries and resumes the interrupted ones (lib/drl/ProbeSweep.hpp, docs/training.md).
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <optional>

#include "core/Application.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "drl/DrlTraining.hpp"
#include "drl/ProbeSweep.hpp"

using namespace dfdrl;

namespace {

/// The index of -entry's value: an entry's name, or its number K (1-based, as -list and job arrays count).
std::size_t entryIndex(const SweepPlan& plan, const std::string& value) {
    if (const auto k = parseNumber(value)) {
        if (*k >= 1 && *k <= static_cast<double>(plan.entries.size()) && *k == static_cast<double>(long(*k)))
            return static_cast<std::size_t>(*k) - 1;
        throw InputError(
            fmt::format("option -entry: {} is not an entry number: the sweep has entries 1 to {}", value,
                        plan.entries.size()));
    }
    return static_cast<std::size_t>(&findEntry(plan, value) - plan.entries.data());
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<ApplicationOption> options = {
        {"list", false, "print the entries (number, name, status) and exit"},
        {"entry", true, "run only this entry: its name or its number in -list"},
        {"collect", false,
         "tabulate the finished entries' results/ folders (copied back from other machines) into "
         "sweep/summary.dat, refusing any that ran with other settings"},
        {"threads", true,
         "threads per SAC update of each training, auto (one per core) or 1-1024 (dfTrain -threads; "
         "default: the cores shared among the trainings that run at once)"},
    };
    return runApplication(
        argc, argv, "probeSweep", "Trains and evaluates an agent for every sensor layout of a sweep.",
        options, [](const ApplicationArgs& args) {
            if (args.has("list") + args.has("entry") + args.has("collect") > 1)
                throw InputError("options -list, -entry and -collect exclude each other");
            const SweepPlan plan = SweepPlan::read(args.caseDir);
            if (args.has("list")) {
                for (std::size_t i = 0; i < plan.entries.size(); ++i)
                    std::printf("%zu\t%s\t%s\n", i + 1, plan.entries[i].name.c_str(),
                                toString(entryStatus(args.caseDir, plan.entries[i])));
                return 0;
            }
            if (args.has("collect")) {
                const std::size_t rows = writeSweepSummary(args.caseDir, plan);
                for (const SweepEntry& e : plan.entries)
                    if (entryStatus(args.caseDir, e) != EntryStatus::finished)
                        log::info("  missing: {}", e.name);
                for (const std::string& name : unplannedResults(args.caseDir, plan))
                    log::warning("{} has results but is no entry of system/probeSweepDict: left out", name);
                log::info("probeSweep: {} of {} entries in {}", rows, plan.entries.size(),
                          (args.caseDir / "sweep/summary.dat").string());
                return 0;
            }
            std::vector<std::size_t> entries(plan.entries.size());
            std::iota(entries.begin(), entries.end(), std::size_t{0});
            if (args.has("entry"))
                entries = {entryIndex(plan, args.get("entry"))};
            for (std::size_t i : entries)
                log::info("  {}", plan.entries[i].name);
            // dfTrain and dfEval are installed beside this program.
            const std::filesystem::path binDir = std::filesystem::canonical("/proc/self/exe").parent_path();
            const std::optional<int> threads =
                args.has("threads") ? std::optional(updateThreadsOption(args.get("threads"))) : std::nullopt;
            runProbeSweep(args.caseDir, plan, entries, binDir, threads);
            return 0;
        });
}
