// What a flow step costs inside a training beyond the solver's own step: the environment's loop
// (drl/FlowControlEnvironment.cpp, stepPhysical) runs, per time step, the actuators' smoothing and
// boundary update, the solver's step and the force coefficients for the reward.  This runs that loop
// on a case and times the three parts in blocks, so that their ratio is measured in one process (a
// loaded machine slows all three alike).
//
//   environmentStepBench [-case DIR] [-blocks N] [-steps N]
//
// DIR: a training case (constant/controlProperties with the actuators, a developed state, as
// dfTrain's), started from its environment's initialTime with the actions held at 0.3 of maxAmplitude.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/Application.hpp"
#include "core/Timer.hpp"
#include "drl/FlowControlEnvironment.hpp"
#include "postProcessing/ForceCoeffs.hpp"

using namespace dfdrl;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "environmentStepBench",
        "Time of the environment's per-step work (actuators, forces) against the solver's step.",
        {{"blocks", true, "timed blocks (default 20)"}, {"steps", true, "time steps per block (default 50)"}},
        [](const ApplicationArgs& args) {
            const int blocks = static_cast<int>(args.positiveNumber("blocks", 20));
            const int steps = static_cast<int>(args.positiveNumber("steps", 50));
            // The environment's own reading of the case, so that the loop below runs what a training runs.
            const FlowControlEnvironment environment(args.caseDir);
            FlowCase flowCase(args.caseDir,
                              {.startTime = environment.initialTime(), .functionObjects = false});
            Actuators actuators(flowCase.flow(), environment.actuation());
            actuators.setAction(Eigen::VectorXd::Constant(actuators.size(), 0.3));
            const auto& [forceName, forceSettings] = *flowCase.forceSettings();
            const std::vector<Label> patches =
                forcePatchIds(flowCase.mesh(), forceSettings.patches, forceName);

            std::vector<double> actuation, flow, forces;
            for (int b = 0; b < blocks; ++b) {
                double a = 0.0, s = 0.0, f = 0.0;
                for (int k = 0; k < steps; ++k) {
                    const double t0 = wallTime();
                    actuators.advance();
                    const double t1 = wallTime();
                    flowCase.flow().advance();
                    const double t2 = wallTime();
                    const ForceCoefficients c =
                        computeForceCoefficients(flowCase.view(), patches, forceSettings);
                    const double t3 = wallTime();
                    if (!std::isfinite(c.Cd))
                        throw Error("the drag is not finite");
                    a += t1 - t0;
                    s += t2 - t1;
                    f += t3 - t2;
                }
                actuation.push_back(a / steps);
                flow.push_back(s / steps);
                forces.push_back(f / steps);
            }
            const double ma = median(actuation), ms = median(flow), mf = median(forces);
            std::printf("%ld cells, %d blocks of %d steps; median ms per step:\n",
                        static_cast<long>(flowCase.mesh().nCells()), blocks, steps);
            std::printf("  actuators %.3f  flow step %.3f  forces %.3f  environment's share beyond the step "
                        "%.1f %%\n",
                        1e3 * ma, 1e3 * ms, 1e3 * mf, 100.0 * (ma + mf) / ms);
            return 0;
        });
}
