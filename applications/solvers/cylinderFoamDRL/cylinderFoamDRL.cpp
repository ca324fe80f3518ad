// cylinderFoamDRL: incompressible flow around the cylinder, with or without control of its actuators.
//
//   cylinderFoamDRL [-case DIR]
//
// Reads the case (system/, constant/, the start time folder), runs to endTime writing time
// folders and postProcessing/ output, and prints a force and Strouhal summary.  If
// constant/controlProperties names a controller, it sets the actuators before every step.
#include <cstdio>

#include "control/FlowControl.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "postProcessing/ForceStatistics.hpp"
#include "run/FlowCase.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    return runApplication(
        argc, argv, "cylinderFoamDRL", "Incompressible Navier-Stokes around the cylinder, projection method.",
        {}, [](const ApplicationArgs& args) {
            FlowCase flowCase(args.caseDir);
            const std::unique_ptr<FlowControl> control = FlowControl::read(flowCase);
            for (const std::string& line : flowCase.describe())
                log::info("{}", line);
            for (const std::string& line :
                 control ? control->describe() : std::vector<std::string>{"controller  : none"})
                log::info("{}", line);
            log::info("");

            const double t0 = wallTime();
            const long steps = control ? flowCase.run([&] { control->beforeStep(); }) : flowCase.run();
            const double wall = wallTime() - t0;
            log::info("");
            log::info("{} steps in {:.2f} s: {:.3f} ms per step ({:.3f} us per cell-step)", steps, wall,
                      steps ? 1e3 * wall / steps : 0.0,
                      steps ? 1e6 * wall / steps / flowCase.mesh().nCells() : 0.0);
            for (const auto& [phase, watch] : flowCase.flow().timers().all())
                log::info("  {:<16} {:6.1f} %", phase, wall > 0 ? 100.0 * watch.seconds() / wall : 0.0);
            for (const std::string& line : flowCase.flow().solverIterations())
                log::info("  iterations of {}", line);

            if (const ForceCoeffs* fc = flowCase.forceCoeffs(); fc && !flowCase.timeHistory().empty()) {
                const auto& t = flowCase.timeHistory();
                const double from = t.front() + 0.5 * (t.back() - t.front());
                const ForceStatistics st = forceStatistics(t, flowCase.cdHistory(), flowCase.clHistory(),
                                                           from, fc->settings().lRef, fc->settings().magUInf);
                log::info("");
                log::info("Force summary over t >= {:g} ({}):", from,
                          !st.shedding     ? "no shedding: the lift is constant"
                          : st.periods > 0 ? fmt::format("{} lift periods", st.periods)
                                           : std::string("fewer than two lift periods"));
                log::info("  Cd mean {:.4f}  max {:.4f}  std {:.4f}", st.meanCd, st.maxCd, st.stdCd);
                log::info("  Cl mean {:+.4f}  max {:.4f}  rms {:.4f}  std {:.2g}", st.meanCl, st.maxCl,
                          st.rmsCl, st.stdCl);
                if (st.periods > 0)
                    log::info("  St {:.4f} (f = {:.4f})", st.strouhal, st.frequency);
            }
            return 0;
        });
}
