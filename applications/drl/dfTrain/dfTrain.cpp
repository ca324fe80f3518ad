// dfTrain: trains a Soft Actor-Critic agent with dynamic-feature states to control the jets
// (paper Algorithm 1).
//
//   dfTrain [-case DIR] [-resume]
//
// Reads constant/agentProperties (the agent), constant/sensorProperties (what it sees) and
// constant/controlProperties (jets, episodes, reward), runs `environments` copies of the flow
// side by side from the stored uncontrolled state, and writes training/learningCurve.dat,
// training/checkpoint and training/policy (lib/control/DrlTraining.hpp, docs/training.md).
#include "control/DrlTraining.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Timer.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(argc, argv, "dfTrain", "Trains a DF-SAC agent on the cylinder's jets.",
                          {{"resume", false, "go on from training/checkpoint"}}, [](const ApplicationArgs& args) {
        DrlTraining training(args.caseDir, args.has("resume"));
        for (const std::string& line : training.describe())
            log::info("{}", line);
        log::info("");
        const double t0 = wallTime();
        const long episodes = training.run();
        log::info("");
        log::info("{} episodes in {:.1f} s; learning curve, checkpoint and policy in {}", episodes,
                  wallTime() - t0, training.outputDir().string());
        return 0;
    });
}
