// End-to-end runs of cylinderMesh and cylinderFoamDRL on a coarse copy of the Re100 tutorial,
// restart continuity, and the errors users get for broken case files.
#include <gtest/gtest.h>

#include "AppTestSupport.hpp"

#include "postProcessing/ForceHistory.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

/// A coarse copy of the tutorial, meshed, ending at endTime.
fs::path coarseCase(const std::string& name, const std::string& endTime, const std::string& writeInterval) {
    RunResult mesher;
    const fs::path dir = coarseTutorialCopy(name, mesher);
    EXPECT_EQ(mesher.status, 0) << mesher.output;
    substituteInFile(dir / "system/controlDict", "endTime: 8", "endTime: " + endTime);
    substituteInFile(dir / "system/controlDict", "writeInterval: 1 ",
                     "writeInterval: " + writeInterval + " ");
    return dir;
}

std::string lastLine(const std::string& text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty())
            last = line;
    return last;
}

} // namespace

TEST(CylinderFoamDRL, CoarseRunWritesTimesForcesAndProbes) {
    const fs::path dir = coarseCase("coarseRun", "0.05", "0.025");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("ms per step"), std::string::npos);
    EXPECT_EQ(r.output.find("iterations of"), std::string::npos) << "direct solvers only"; // cholmod
    EXPECT_TRUE(fs::exists(dir / "0.025/U"));
    EXPECT_TRUE(fs::exists(dir / "0.05/p"));
    EXPECT_TRUE(fs::exists(dir / "0.05/phi"));
    const std::string coeffs = readFile(dir / "postProcessing/forceCoeffs/0/coefficient.dat");
    EXPECT_NE(coeffs.find("# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v\tQstar_jet1\tQstar_jet2\n"),
              std::string::npos);
    // 100 steps plus the initial state
    EXPECT_EQ(std::count(coeffs.begin(), coeffs.end(), '\n'), 10 + 101);
    EXPECT_TRUE(fs::exists(dir / "postProcessing/probes/0/p.dat"));
}

TEST(CylinderFoamDRL, RestartContinuesAsIfUninterrupted) {
    const fs::path straight = coarseCase("straight", "0.02", "0.01");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + straight.string()).status, 0);

    const fs::path restarted = coarseCase("restarted", "0.01", "0.01");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + restarted.string()).status, 0);
    substituteInFile(restarted / "system/controlDict", "endTime: 0.01", "endTime: 0.02");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + restarted.string());
    ASSERT_EQ(r.status, 0) << r.output;

    EXPECT_EQ(readFile(straight / "0.02/U"), readFile(restarted / "0.02/U"));
    EXPECT_EQ(readFile(straight / "0.02/p"), readFile(restarted / "0.02/p"));
    const std::string a = lastLine(readFile(straight / "postProcessing/forceCoeffs/0/coefficient.dat"));
    const std::string b = lastLine(readFile(restarted / "postProcessing/forceCoeffs/0.01/coefficient.dat"));
    EXPECT_EQ(a, b);
    // The merged history of the two runs holds every sample of the straight run, once.
    const dfdrl::ForceHistory one = dfdrl::ForceHistory::readFunctionObject(straight);
    const dfdrl::ForceHistory two = dfdrl::ForceHistory::readFunctionObject(restarted);
    EXPECT_EQ(one.size(), 41u); // the initial state and 40 steps
    EXPECT_EQ(two.time(), one.time());
    for (const std::string& name : one.columnNames())
        EXPECT_EQ(two.column(name), one.column(name)) << name;
}

// A straight run to t = 0.021 and one restarted from t = 0.0105, both of the coarse case as `edit`
// leaves it, must end with the same fields and forces.
static void expectRestartContinuesBitForBit(const std::string& name,
                                            const std::function<void(const fs::path&)>& edit) {
    const auto editedCase = [&](const std::string& suffix, const std::string& endTime) {
        const fs::path dir = coarseCase(name + suffix, endTime, "0.0105");
        edit(dir);
        return dir;
    };
    const fs::path straight = editedCase("Straight", "0.021");
    const RunResult s = run((binDir / "cylinderFoamDRL").string() + " -case " + straight.string());
    ASSERT_EQ(s.status, 0) << s.output;

    const fs::path restarted = editedCase("Restarted", "0.0105");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + restarted.string()).status, 0);
    substituteInFile(restarted / "system/controlDict", "endTime: 0.0105", "endTime: 0.021");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + restarted.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("not bit for bit"), std::string::npos) << r.output;

    for (const char* field : {"0.021/U", "0.021/p"}) // whole files: too long to print
        EXPECT_TRUE(readFile(straight / field) == readFile(restarted / field)) << field << " differs";
    const std::string a = lastLine(readFile(straight / "postProcessing/forceCoeffs/0/coefficient.dat"));
    const std::string b = lastLine(readFile(restarted / "postProcessing/forceCoeffs/0.0105/coefficient.dat"));
    EXPECT_EQ(a, b);
}

// Under sinusoidal control (a new action every 5 steps, restarted mid-action) the restart must
// continue bit for bit as well: the law's time may not depend on how the run got there.
TEST(CylinderFoamDRL, RestartUnderSinusoidalControlContinuesBitForBit) {
    expectRestartContinuesBitForBit("sinusoid", [](const fs::path& dir) {
        substituteInFile(dir / "constant/controlProperties", "actionInterval: 0.025",
                         "actionInterval: 0.0025");
        substituteInFile(dir / "constant/controlProperties", "type: none ",
                         "type: sinusoid\n  amplitude: 1\n  frequency: 7.3\n  phase: 10\n ");
    });
}

// With two actuators, the jets and the turning cylinder (amplitude and ω both from the written time folder),
// each on a sinusoid of its own.
TEST(CylinderFoamDRL, RestartUnderTwoActuatorsContinuesBitForBit) {
    expectRestartContinuesBitForBit("twoActuators", [](const fs::path& dir) {
        makeCylinderRotate(dir / "0/U");
        replaceActuation(dir, std::regex_replace(jetsAndRotation, std::regex("actionInterval: 0.025"),
                                                 "actionInterval: 0.0025"));
        substituteInFile(dir / "constant/controlProperties", "type: none ",
                         "type: sinusoid\n  amplitude: [1, 15]\n  frequency: [7.3, 11]\n  phase: [10, 0]\n ");
    });
}

// With a non-orthogonal corrector the next step starts from the last δp: written as pressureIncrement.
TEST(CylinderFoamDRL, RestartWithANonOrthogonalCorrectorContinuesBitForBit) {
    expectRestartContinuesBitForBit("corrector", [](const fs::path& dir) {
        substituteInFile(dir / "system/fvSolution", "nNonOrthogonalCorrectors: 0",
                         "nNonOrthogonalCorrectors: 1");
    });
}

// Semi-implicit convection extrapolates the convecting flux from the last two steps: φⁿ⁻¹ is written as
// phi_0.
static void makeConvectionSemiImplicit(const fs::path& dir) {
    substituteInFile(dir / "system/fvSolution", "maxCourant: 5", "convection: semiImplicit\n  maxCourant: 5");
    substituteInFile(dir / "system/fvSolution", "  U:\n    solver: cholmod\n    ordering: amd",
                     "  U:\n    solver: biCGStab\n    tolerance: 1e-8");
}

TEST(CylinderFoamDRL, RestartWithSemiImplicitConvectionContinuesBitForBit) {
    expectRestartContinuesBitForBit("semiImplicit", makeConvectionSemiImplicit);
    EXPECT_TRUE(fs::exists(fs::temp_directory_path() / "dfdrl_semiImplicitRestarted/0.0105/phi_0"));
}

// A time folder written with explicit convection holds C(uⁿ⁻¹), which semi-implicit convection cannot use:
// the run says so and starts the convection term afresh.
TEST(CylinderFoamDRL, SemiImplicitRunFromAnExplicitRunsFolderSaysItStartsAfresh) {
    const fs::path dir = coarseCase("explicitThenSemiImplicit", "0.0105", "0.0105");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string()).status, 0);
    makeConvectionSemiImplicit(dir);
    substituteInFile(dir / "system/controlDict", "endTime: 0.0105", "endTime: 0.021");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("was written with explicit convection and this run takes it semi-implicitly"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::exists(dir / "0.021/phi_0"));
    // the closing summary counts the biCGStab iterations of its velocity solve, as OpenFOAM's No Iterations
    EXPECT_TRUE(std::regex_search(
        r.output, std::regex(R"(iterations of U0,1: [0-9.]+ per solve \(at most [1-9][0-9]*\))")))
        << r.output;
}

// The first step reports its Courant number, and explicit convection past where it tends to diverge says so
// once, with the way out; semi-implicit convection does not.
TEST(CylinderFoamDRL, ExplicitConvectionWarnsOnceWhenItsCourantNumberPassesItsLimit) {
    const fs::path dir = coarseCase("courantWarning", "0.02", "0.02");
    substituteInFile(dir / "system/controlDict", "deltaT: 5.0e-4", "deltaT: 2.5e-3");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Time = 0.0025     Courant max"), std::string::npos) << r.output;
    const std::string warning =
        "with explicit convection, which tends to diverge above about 0.7: reduce deltaT "
        "(system/controlDict) or set `projection.convection: semiImplicit`";
    const std::size_t first = r.output.find(warning);
    EXPECT_NE(first, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(warning, first + 1), std::string::npos) << "said more than once:\n" << r.output;

    makeConvectionSemiImplicit(dir);
    substituteInFile(dir / "system/controlDict", "startFrom: latestTime", "startFrom: startTime");
    const RunResult s = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(s.status, 0) << s.output;
    EXPECT_EQ(s.output.find("tends to diverge"), std::string::npos) << s.output;
}

// An inflow that follows a table (restarted between two of its points) continues bit for bit too, and
// the written inlet keeps the table.
TEST(CylinderFoamDRL, RestartMidTableOfTheInflowContinuesBitForBit) {
    expectRestartContinuesBitForBit("inletTable", [](const fs::path& dir) {
        substituteInFile(dir / "0/U", "Um              1.5;",
                         "Um              table ((0 1.2) (0.015 1.5) (1 1.5));");
    });
    const std::string written = readFile(fs::temp_directory_path() / "dfdrl_inletTableRestarted/0.0105/U");
    EXPECT_NE(written.find("table ( ( 0 1.2 ) ( 0.015 1.5 ) ( 1 1.5 ) );"), std::string::npos) << written;
}

// Time averages (fieldAverage, from t = 0.005) are written with each time and continue bit for bit after a
// restart; the means of the written time differ from its instantaneous fields.
TEST(CylinderFoamDRL, FieldAverageContinuesBitForBitAfterARestart) {
    expectRestartContinuesBitForBit("fieldAverage", [](const fs::path& dir) {
        std::ofstream(dir / "system/controlDict", std::ios::app)
            << "  fieldAverage1:\n    type: fieldAverage\n    fields: [U, p]\n    timeStart: 0.005\n";
    });
    const fs::path straight = fs::temp_directory_path() / "dfdrl_fieldAverageStraight";
    const fs::path restarted = fs::temp_directory_path() / "dfdrl_fieldAverageRestarted";
    for (const char* file : {"0.021/UMean", "0.021/pMean", "0.021/uniform/functionObjects/fieldAverage1"}) {
        ASSERT_TRUE(fs::exists(straight / file)) << file;
        EXPECT_TRUE(readFile(straight / file) == readFile(restarted / file)) << file << " differs";
    }
    EXPECT_TRUE(fs::exists(restarted / "0.0105/UMean"));
    EXPECT_NE(readFile(straight / "0.021/uniform/functionObjects/fieldAverage1").find("U: 0.016"),
              std::string::npos)
        << readFile(straight / "0.021/uniform/functionObjects/fieldAverage1");
    EXPECT_NE(readFile(straight / "0.021/UMean"), readFile(straight / "0.021/U"));
}

// A run that diverges stops with the time, the cell and the Courant number, exits non-zero, and
// leaves the time folders written before it complete (none half-written for the failed step).
TEST(CylinderFoamDRL, DivergenceStopsTheRunAndKeepsTheLastGoodTime) {
    const fs::path dir = coarseCase("diverging", "0.01", "0.01");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string()).status, 0);
    const std::string good = readFile(dir / "0.01/U");
    substituteInFile(dir / "system/controlDict", "endTime: 0.01", "endTime: 0.02");
    substituteInFile(dir / "system/fvSolution", "maxCourant: 5", "maxCourant: 0.001");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("time 0.0105 (step 21): Courant number"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("exceeds maxCourant 0.001"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the last written time folder holds the last good state"), std::string::npos)
        << r.output;
    EXPECT_EQ(readFile(dir / "0.01/U"), good);
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST(CylinderFoamDRLInputErrors, TypoInControlDictNamesFileLineAndKey) {
    const fs::path dir = coarseCase("typo", "0.01", "0.01");
    substituteInFile(dir / "system/controlDict", "reportInterval:", "reportIntervall:");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(
        r.output.find("system/controlDict:8:reportIntervall: unknown key 'reportIntervall' (did you mean "
                      "'reportInterval'?)"),
        std::string::npos)
        << r.output;
}

TEST(CylinderFoamDRLInputErrors, UnknownBoundaryConditionListsTheValidOnes) {
    const fs::path dir = coarseCase("badBC", "0.01", "0.01");
    substituteInFile(dir / "0/U", "type            zeroGradient;", "type            zeroGradiant;");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("0/U:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("boundaryField.outlet.type: unknown boundary condition 'zeroGradiant'"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("zeroGradient"), std::string::npos) << r.output;
}

TEST(CylinderFoamDRLInputErrors, PatchMissingFromFieldFile) {
    const fs::path dir = coarseCase("missingPatch", "0.01", "0.01");
    substituteInFile(dir / "0/p", "\"\\(walls\\|cylinder\\|jet1\\|jet2\\)\"", "\"(walls|cylinder|jet1)\"");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("no entry for the mesh's patch 'jet2'"), std::string::npos) << r.output;
}

TEST(CylinderFoamDRLInputErrors, MissingCaseFolder) {
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case /nonexistent/case");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("case folder '/nonexistent/case' does not exist"), std::string::npos) << r.output;
}

// Function names become folder names: one that climbs out of postProcessing/ or is absolute is
// an error at its line, and nothing is written for it.
TEST(CylinderFoamDRLInputErrors, FunctionNameThatIsAPathNamesFileLineAndKey) {
    const fs::path dir = coarseCase("functionName", "0.001", "0.001");
    const fs::path outside = dir.parent_path() / ("dfdrl_escaped_" + dir.filename().string());
    fs::remove_all(outside);
    for (const std::string& name : {"../../" + outside.filename().string(), outside.string()}) {
        const std::string before = readFile(dir / "system/controlDict");
        substituteInFile(dir / "system/controlDict", "\n  probes:", "\n  " + name + ":");
        const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
        EXPECT_NE(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("system/controlDict:18:functions." + name + ": '" + name +
                                "' is not a valid function name"),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(outside)) << name;
        std::ofstream(dir / "system/controlDict") << before;
    }
}

// A full disk under postProcessing/ (coefficient.dat linked to /dev/full) stops the run with an
// error naming the file, instead of a run that exits 0 with an empty history.
TEST(CylinderFoamDRL, FailedForceWriteStopsTheRunNamingTheFile) {
    const fs::path dir = coarseCase("fullDisk", "0.002", "0.002");
    fs::create_directories(dir / "postProcessing/forceCoeffs/0");
    fs::create_symlink("/dev/full", dir / "postProcessing/forceCoeffs/0/coefficient.dat");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("postProcessing/forceCoeffs/0/coefficient.dat: write failed"), std::string::npos)
        << r.output;
}

// A time folder that cannot be written whole (a file-size limit, as a full disk) is an error and
// leaves no hidden half-written .<time>.partial folder.
TEST(CylinderFoamDRL, FailedTimeWriteLeavesNoPartialFolder) {
    const fs::path dir = coarseCase("fullDiskTime", "0.001", "0.001");
    // SIGXFSZ ignored, so that the write past the limit fails (EFBIG) instead of killing the program.
    const RunResult r = run("sh -c \"trap '' XFSZ; ulimit -f 100; exec " +
                            (binDir / "cylinderFoamDRL").string() + " -case " + dir.string() + "\"");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("write failed"), std::string::npos) << r.output;
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
    EXPECT_FALSE(fs::exists(dir / "0.001"));
}

// A write that fails part-way through the mesh (here a file-size limit, as a full disk would)
// keeps the old polyMesh whole and leaves no partial or temporary files.
TEST(CylinderMesh, FailedWriteKeepsTheOldMesh) {
    RunResult mesher;
    const fs::path dir = coarseTutorialCopy("meshFullDisk", mesher);
    ASSERT_EQ(mesher.status, 0) << mesher.output;
    std::map<std::string, std::string> before;
    for (const auto& entry : fs::directory_iterator(dir / "constant/polyMesh"))
        before[entry.path().filename().string()] = readFile(entry.path());
    substituteInFile(dir / "system/cylinderMeshDict", "preset: coarse", "preset: gridII");
    // SIGXFSZ ignored, so that the write past the limit fails (EFBIG) instead of killing the program.
    const RunResult r = run("sh -c \"trap '' XFSZ; ulimit -f 1024; exec " +
                            (binDir / "cylinderMesh").string() + " -case " + dir.string() + "\"");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("write failed"), std::string::npos) << r.output;
    std::map<std::string, std::string> after;
    for (const auto& entry : fs::directory_iterator(dir / "constant/polyMesh"))
        after[entry.path().filename().string()] = readFile(entry.path());
    EXPECT_EQ(after, before);
    for (const auto& entry : fs::recursive_directory_iterator(dir / "constant"))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    EXPECT_FALSE(fs::exists(dir / "constant/.polyMesh.partial"));
}

// Too few digits for the write times: an error before the first step, not a later time folder
// silently replacing an earlier one.
TEST(CylinderFoamDRLInputErrors, TimePrecisionThatMergesWriteTimesNamesTheKey) {
    const fs::path dir = coarseCase("timePrecision", "0.002", "0.0005");
    substituteInFile(dir / "system/controlDict", "reportInterval: 500",
                     "reportInterval: 500\ntimePrecision: 1");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("system/controlDict:9:timePrecision: 1 significant digits cannot tell the times"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "0.001"));
    EXPECT_FALSE(fs::exists(dir / "0.002"));

    // With enough digits the same run writes every step's folder.
    substituteInFile(dir / "system/controlDict", "timePrecision: 1", "timePrecision: 2");
    const RunResult ok = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    ASSERT_EQ(ok.status, 0) << ok.output;
    for (const char* time : {"0.0005", "0.001", "0.0015", "0.002"})
        EXPECT_TRUE(fs::exists(dir / time / "U")) << time;
}

TEST(CylinderFoamDRLInputErrors, NonsenseRangesAreRefusedNamingFileLineAndKey) {
    const fs::path dir = coarseCase("ranges", "0.01", "0.01");
    struct Edit {
        std::string file, pattern, replacement, message;
    };
    const std::vector<Edit> edits{
        {"system/controlDict", "reportInterval: 500", "reportInterval: 0",
         "system/controlDict:8:reportInterval: must be at least 1, not 0"},
        {"system/controlDict", "endTime: 0.01", "endTime: 0",
         "system/controlDict:5:endTime: endTime 0 must be after"},
        {"system/controlDict", "endTime: 0.01", "endTime: .nan",
         "system/controlDict:5:endTime: expected a finite"},
        {"system/controlDict", "endTime: 0.01", "endTime: .inf",
         "system/controlDict:5:endTime: expected a finite"},
        {"system/controlDict", "deltaT: 5.0e-4", "deltaT: 1e-300",
         "system/controlDict:6:deltaT: deltaT 1e-300 makes"},
        {"system/fvSolution", "maxCourant: 5", "maxCourant: .nan",
         "system/fvSolution:12:projection.maxCourant"},
        {"system/fvSchemes", "U\\): linear ", "U): limitedLinearV 2 ",
         "system/fvSchemes:5:divSchemes.div(phi,U): limitedLinearV needs its coefficient k in (0, 1]"},
        {"system/fvSolution", "maxCourant: 5", "rhieChowScale: 0\n  maxCourant: 5",
         "system/fvSolution:12:projection.rhieChowScale"},
        {"system/fvSolution", "fluxInterpolation: consistent",
         "fluxInterpolation: timeStepScaled\n  rhieChowScale: 0.5",
         "system/fvSolution:12:projection.rhieChowScale: scales the smoothing of `fluxInterpolation: "
         "consistent` only"},
        {"system/fvSolution", "maxCourant: 5", "faceVelocity: cubic\n  maxCourant: 5",
         "system/fvSolution:12:projection.faceVelocity: unknown value 'cubic'"},
        {"system/fvSolution", "maxCourant: 5", "convection: implicit\n  maxCourant: 5",
         "system/fvSolution:12:projection.convection: unknown value 'implicit'"},
        {"system/fvSolution", "maxCourant: 5", "convection: semiImplicit\n  maxCourant: 5",
         "system/fvSolution:7:solvers.U.solver: 'cholmod' solves symmetric matrices only; "
         "`projection.convection: "
         "semiImplicit` makes the velocity matrix non-symmetric (use biCGStab)"},
        {"0/U", "Um              1.5;", "Um              nan;",
         "0/U:22:boundaryField.inlet.Um: expected a finite"},
    };
    for (const Edit& e : edits) {
        const std::string original = readFile(dir / e.file);
        substituteInFile(dir / e.file, e.pattern, e.replacement);
        const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
        std::ofstream(dir / e.file) << original;
        EXPECT_NE(r.status, 0) << e.replacement;
        EXPECT_NE(r.output.find(e.message), std::string::npos) << e.replacement << ":\n" << r.output;
    }
}

TEST(CylinderFoamDRL, RestartWithoutTheOldConvectionTermWarnsItIsNotExact) {
    const fs::path dir = coarseCase("inexactRestart", "0.002", "0.002");
    ASSERT_EQ(run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string()).status, 0);
    fs::remove(dir / "0.002/convectionU_0");
    substituteInFile(dir / "system/controlDict", "endTime: 0.002", "endTime: 0.003");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("0.002 lacks convectionU_0: the run continues from it, but not bit for bit"),
              std::string::npos)
        << r.output;
}
