// dfTrain: trains an agent (Soft Actor-Critic by default, or PPO: `algorithm:` in agentProperties) with
// dynamic-feature states to control the jets (paper Algorithm 1).
//
//   dfTrain [-case DIR] [-resume] [-threads N|auto]
//
// Reads constant/agentProperties (the agent), constant/sensorProperties (what it sees) and
// constant/controlProperties (jets, episodes, reward), runs `environments` copies of the flow
// side by side from the stored uncontrolled state, and writes training/learningCurve.dat,
// training/checkpoint and training/policy (lib/drl/DrlTraining.hpp, docs/training.md).
// -threads replaces sac.threads for this run (probeSweep shares the cores among its trainings so).
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Timer.hpp"
#include "drl/DrlTraining.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "dfTrain", "Trains a DF-SAC (or PPO) agent on the cylinder's jets.",
        {{"resume", false, "go on from training/checkpoint"},
         {"threads", true,
          "threads per SAC update, auto (one per core) or 1-1024, instead of sac.threads "
          "(the same result for any number)"}},
        [](const ApplicationArgs& args) {
            DrlTraining training(args.caseDir, args.has("resume"),
                                 args.has("threads") ? std::optional(updateThreadsOption(args.get("threads")))
                                                     : std::nullopt);
            for (const std::string& line : training.describe())
                log::info("{}", line);
            log::info("");
            const double t0 = wallTime();
            const long episodes = training.run();
            log::info("");
            const double wall = wallTime() - t0;
            const TrainingThroughput& t = training.throughput();
            log::info("{} episodes in {:.1f} s; learning curve, checkpoint and policy in {}", episodes, wall,
                      training.outputDir().string());
            if (wall > 0 && t.envSteps > 0)
                log::info("throughput: {:.2f} actions/s ({:.1f} flow steps/s), {:.1f} {} updates/s; wall "
                          "time in the "
                          "flows {:.1f} %, in the agent {:.1f} %",
                          t.envSteps / wall, t.envSteps * training.stepsPerAction() / wall, t.updates / wall,
                          training.properties().algorithm, 100 * t.environmentSeconds / wall,
                          100 * t.agentSeconds / wall);
            return 0;
        });
}
