// What a flow step costs inside a training beyond the solver's own step: the environment's loop
// (drl/FlowControlEnvironment.cpp, stepPhysical) runs, per time step, the actuators' smoothing and
// boundary update, the solver's step and the force coefficients for the reward.  This runs that loop
// on a case and times the three parts in blocks, so that their ratio is measured in one process (a
// loaded machine slows all three alike).
//
//   environmentStepBench CASE [blocks [steps per block]]
//
// CASE: a training case (constant/controlProperties with the actuators, a developed state, as
// dfTrain's), started from its environment's initialTime with the actions held at 0.3 of maxAmplitude.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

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
    if (argc < 2) {
        std::fprintf(stderr, "usage: environmentStepBench CASE [blocks [steps per block]]\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    const int blocks = argc > 2 ? std::atoi(argv[2]) : 20;
    const int steps = argc > 3 ? std::atoi(argv[3]) : 50;
    try {
        // The environment's own reading of the case, so that the loop below runs what a training runs.
        const FlowControlEnvironment environment(dir);
        FlowCase flowCase(dir, {.startTime = environment.initialTime(), .functionObjects = false});
        Actuators actuators(flowCase.flow(), environment.actuation());
        actuators.setAction(Eigen::VectorXd::Constant(actuators.size(), 0.3));
        const auto& [forceName, forceSettings] = *flowCase.forceSettings();
        const std::vector<Label> patches = forcePatchIds(flowCase.mesh(), forceSettings.patches, forceName);

        std::vector<double> actuation, flow, forces;
        for (int b = 0; b < blocks; ++b) {
            double a = 0.0, s = 0.0, f = 0.0;
            for (int k = 0; k < steps; ++k) {
                const double t0 = wallTime();
                actuators.advance();
                const double t1 = wallTime();
                flowCase.flow().advance();
                const double t2 = wallTime();
                const ForceCoefficients c = computeForceCoefficients(flowCase.view(), patches, forceSettings);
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
        std::printf(
            "  actuators %.3f  flow step %.3f  forces %.3f  environment's share beyond the step %.1f %%\n",
            1e3 * ma, 1e3 * ms, 1e3 * mf, 100.0 * (ma + mf) / ms);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "environmentStepBench: %s\n", e.what());
        return 1;
    }
    return 0;
}
