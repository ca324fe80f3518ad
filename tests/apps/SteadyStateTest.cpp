// A steady flow does not depend on the time step that marched it there: Schäfer–Turek's steady
// case 2D-1 (Re = 20: Um = 0.3, Ū = 0.2) on the coarse preset, run by cylinderFoamDRL with
// `stopAt: steadyState` at two time steps.  With the consistent face fluxes (the default) the two
// steady force coefficients agree to the steady tolerance; the former Δt-scaled pressure smoothing
// moves them by about 1e-3 (the check that the comparison can tell).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

struct SteadyResult {
    double time = 0.0, cd = 0.0, cl = 0.0; // the last row of coefficient.dat
};

SteadyResult steadyRun(const std::string& deltaT, const std::string& fluxInterpolation,
                       const std::string& rhieChowScale = "", bool semiImplicit = false) {
    RunResult mesher;
    const fs::path dir =
        coarseTutorialCopy("steady_" + fluxInterpolation + rhieChowScale + "_" + deltaT +
                               (semiImplicit ? "_semiImplicit_" : "_") + std::to_string(::getpid()),
                           mesher);
    EXPECT_EQ(mesher.status, 0) << mesher.output;
    substituteInFile(dir / "0/U", "Um              1.5;", "Um              0.3;");
    substituteInFile(dir / "system/controlDict", "magUInf: 1 ", "magUInf: 0.2 ");
    substituteInFile(dir / "system/controlDict", "endTime: 8 ",
                     "endTime: 60\nstopAt: steadyState\nsteadyState:\n  tolerance: 1.0e-7\n");
    substituteInFile(dir / "system/controlDict", "deltaT: 5.0e-4", "deltaT: " + deltaT);
    substituteInFile(dir / "system/controlDict", "writeInterval: 1 ", "writeInterval: 100 ");
    substituteInFile(dir / "system/fvSolution", "fluxInterpolation: consistent",
                     "fluxInterpolation: " + fluxInterpolation);
    if (!rhieChowScale.empty())
        substituteInFile(dir / "system/fvSolution", "maxCourant: 5",
                         "rhieChowScale: " + rhieChowScale + "\n  maxCourant: 5");
    if (semiImplicit) {
        substituteInFile(dir / "system/fvSolution", "maxCourant: 5",
                         "convection: semiImplicit\n  maxCourant: 5");
        substituteInFile(dir / "system/fvSolution", "  U:\n    solver: cholmod\n    ordering: amd",
                         "  U:\n    solver: biCGStab\n    tolerance: 1e-10");
    }
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("steady: max |du/dt|"), std::string::npos) << r.output;

    SteadyResult last;
    std::istringstream in(readFile(dir / "postProcessing/forceCoeffs/0/coefficient.dat"));
    std::string line;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') {
            std::istringstream row(line);
            row >> last.time >> last.cd >> last.cl;
        }
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
    return last;
}

} // namespace

TEST(SteadyState, ForcesDoNotDependOnTheTimeStep) {
    const SteadyResult a = steadyRun("4.0e-3", "consistent"), b = steadyRun("2.0e-3", "consistent");
    std::printf("steady at t = %g (dt 4e-3) and t = %g (dt 2e-3): Cd %.8f / %.8f, Cl %.8f / %.8f\n", a.time,
                b.time, a.cd, b.cd, a.cl, b.cl);
    EXPECT_LT(a.time, 60.0); // stopped when steady, not at endTime
    EXPECT_NEAR(a.cd, b.cd, 2e-6 * a.cd);
    EXPECT_NEAR(a.cl, b.cl, 2e-6 * a.cd);
}

// Semi-implicit convection solves the same steady equations: at a time step four times the explicit run's
// it reaches the explicit run's steady forces.
TEST(SteadyState, SemiImplicitConvectionReachesTheSameSteadyState) {
    const SteadyResult a = steadyRun("4.0e-3", "consistent"), b = steadyRun("1.6e-2", "consistent", "", true);
    std::printf("steady, explicit dt 4e-3 (t = %g) / semi-implicit dt 1.6e-2 (t = %g): Cd %.8f / %.8f, Cl "
                "%.8f / %.8f\n",
                a.time, b.time, a.cd, b.cd, a.cl, b.cl);
    EXPECT_LT(b.time, 60.0);
    EXPECT_NEAR(a.cd, b.cd, 2e-6 * a.cd);
    EXPECT_NEAR(a.cl, b.cl, 2e-6 * a.cd);
}

// Less smoothing (a quarter of τ RC) moves the steady state, but it stays free of Δt.
TEST(SteadyState, AScaledSmoothingStaysFreeOfTheTimeStep) {
    const SteadyResult a = steadyRun("4.0e-3", "consistent", "0.25"),
                       b = steadyRun("2.0e-3", "consistent", "0.25");
    const SteadyResult full = steadyRun("4.0e-3", "consistent");
    std::printf("rhieChowScale 0.25, dt 4e-3 / 2e-3: Cd %.8f / %.8f, Cl %.8f / %.8f (scale 1: Cd %.8f)\n",
                a.cd, b.cd, a.cl, b.cl, full.cd);
    EXPECT_NEAR(a.cd, b.cd, 2e-6 * a.cd);
    EXPECT_NEAR(a.cl, b.cl, 2e-6 * a.cd);
    EXPECT_GT(std::abs(a.cd - full.cd), 1e-4 * a.cd); // the key does reach the solver
}

TEST(SteadyState, TimeStepScaledSmoothingMovesTheSteadyState) {
    const SteadyResult a = steadyRun("4.0e-3", "timeStepScaled"), b = steadyRun("2.0e-3", "timeStepScaled");
    std::printf("timeStepScaled, dt 4e-3 / 2e-3: Cd %.8f / %.8f, Cl %.8f / %.8f\n", a.cd, b.cd, a.cl, b.cl);
    EXPECT_GT(std::abs(a.cd - b.cd), 1e-4 * a.cd);
}
