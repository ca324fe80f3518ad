// The case scripts of cases/cylinder2D-blockMesh as a user runs them (on a copy): `Allrun -meshOnly`
// with -refine and -rhieChowScale makes the run folder from the tutorial, scales the blockMeshDict's
// cell counts, puts the smoothing's scale into fvSolution, and meshes with OpenFOAM's blockMesh.
// Skipped where blockMesh is not installed (etc/install-dependencies.sh --openfoam).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

// A copy of cases/cylinder2D-blockMesh under a fresh temporary root, in the layout its scripts expect (the
// tutorial at ../../tutorials, blockMesh.sh at ..); returns the copied case folder.
fs::path copyOfCase(const std::string& name) {
    const fs::path root = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(root);
    const fs::path source = fs::path(DFDRL_SOURCE_DIR);
    const fs::path caseDir = root / "cases/cylinder2D-blockMesh";
    fs::create_directories(caseDir);
    for (const char* part :
         {"Allrun", "Allclean", "Allrun.pimpleFoam", "README.md", "makeAnnulusDict.py", "system", "openfoam"})
        fs::copy(source / "cases/cylinder2D-blockMesh" / part, caseDir / part, fs::copy_options::recursive);
    fs::copy(source / "cases/blockMesh.sh", root / "cases/blockMesh.sh");
    fs::create_directory_symlink(source / "tutorials", root / "tutorials");
    return caseDir;
}

} // namespace

TEST(BlockMeshCase, AllrunMeshOnlyRefinesAndSetsTheSmoothing) {
    if (run("command -v blockMesh").status != 0)
        GTEST_SKIP() << "no blockMesh (etc/install-dependencies.sh --openfoam)";
    const fs::path caseDir = copyOfCase("dfdrl_blockMeshCase");
    const fs::path root = caseDir.parent_path().parent_path();

    const RunResult r = run("DFDRL_BIN=" + binDir.string() + " " + (caseDir / "Allrun").string() +
                            " -meshOnly -refine 1.5 -rhieChowScale 0.5");
    ASSERT_EQ(r.status, 0) << r.output;
    const fs::path runDir = caseDir / "run.refine1.5.rhieChowScale0.5";
    EXPECT_TRUE(fs::exists(runDir / "constant/polyMesh/owner")) << r.output;
    EXPECT_NE(readFile(runDir / "system/fvSolution").find("projection:\n  rhieChowScale: 0.5\n"),
              std::string::npos)
        << readFile(runDir / "system/fvSolution");
    const std::string dict = readFile(runDir / "system/blockMeshDict");
    EXPECT_NE(dict.find("nRing       42;"), std::string::npos) << dict; // 28 × 1.5
    EXPECT_NE(readFile(runDir / "log.checkMesh").find("Mesh OK"), std::string::npos);
    EXPECT_FALSE(fs::exists(runDir / "log.cylinderFoamDRL")); // -meshOnly

    // The second mesh: the O-grid split at a circle, the dictionary the one its script writes.
    const RunResult annulus = run("DFDRL_BIN=" + binDir.string() + " " + (caseDir / "Allrun").string() +
                                  " -mesh annulus -meshOnly");
    ASSERT_EQ(annulus.status, 0) << annulus.output;
    const std::string checkMesh = readFile(caseDir / "run.annulus/log.checkMesh");
    EXPECT_NE(checkMesh.find("cells:            17015"), std::string::npos) << checkMesh;
    EXPECT_NE(checkMesh.find("Mesh OK"), std::string::npos) << checkMesh;
    const RunResult written = run("cd " + caseDir.string() + " && python3 makeAnnulusDict.py");
    ASSERT_EQ(written.status, 0) << written.output;
    EXPECT_EQ(written.output, readFile(caseDir / "system/blockMeshDict.annulus"))
        << "system/blockMeshDict.annulus is not what makeAnnulusDict.py writes";

    // -semiImplicit: the Re 500 tutorial's convection and velocity solver, in a folder of its own.
    const RunResult semi = run("DFDRL_BIN=" + binDir.string() + " " + (caseDir / "Allrun").string() +
                               " -mesh annulus -semiImplicit -meshOnly");
    ASSERT_EQ(semi.status, 0) << semi.output;
    const std::string fvSolution = readFile(caseDir / "run.annulus.semiImplicit/system/fvSolution");
    EXPECT_NE(
        fvSolution.find(
            "  U:\n    solver: biCGStab\n    tolerance: 1e-8\nprojection:\n  convection: semiImplicit\n"),
        std::string::npos)
        << fvSolution;

    // An unknown option or mesh prints the usage and fails.
    EXPECT_NE(run((caseDir / "Allrun").string() + " -nonsense").status, 0);
    EXPECT_NE(run((caseDir / "Allrun").string() + " -mesh square -meshOnly").status, 0);
    ASSERT_EQ(run((caseDir / "Allclean").string()).status, 0);
    EXPECT_FALSE(fs::exists(runDir));
    EXPECT_FALSE(fs::exists(caseDir / "run.annulus"));
    EXPECT_FALSE(fs::exists(caseDir / "run.annulus.semiImplicit"));
    if (!HasFailure())
        fs::remove_all(root);
}

// The annulus mesh's 2D-2 at the tutorials' Δt 5e-4 against pimpleFoam on the same mesh, extrapolated to
// Δt → 0 from its runs at 5e-4, 2.5e-4 and 1.25e-4 (first order; docs/validation.md, "pimpleFoam's lift is
// first order in Δt": C_D,max 3.21421, C_L,max 0.97113, St 0.30085).  Ours at 5e-4 measured 3.21472, 0.96889,
// 0.30126; the bounds hold it to the agreement documented there.  About 1–2 min.
TEST(ValidationBlockMeshAnnulus, TwoDTwoAgreesWithPimpleFoamConvergedInTime) {
    if (run("command -v blockMesh").status != 0)
        GTEST_SKIP() << "no blockMesh (etc/install-dependencies.sh --openfoam)";
    const fs::path caseDir = copyOfCase("dfdrl_blockMeshAnnulus");
    const fs::path root = caseDir.parent_path().parent_path();

    const RunResult r =
        run("DFDRL_BIN=" + binDir.string() + " " + (caseDir / "Allrun").string() + " -mesh annulus");
    ASSERT_EQ(r.status, 0) << r.output;
    std::map<std::string, double> summary;
    std::istringstream in(readFile(caseDir / "run.annulus/postProcessing/forceCoeffs/forceSummary.dat"));
    for (std::string key, value; in >> key >> value;)
        if (key[0] != '#')
            summary[key] = std::atof(value.c_str());
        else
            std::getline(in, value);
    std::printf("annulus, dt 5e-4: Cd,max %.5f  Cl,max %.5f  St %.5f\n", summary["maxCd"], summary["maxCl"],
                summary["StCrossings"]);
    EXPECT_NEAR(summary["maxCd"], 3.21421, 0.001 * 3.21421);
    EXPECT_NEAR(summary["maxCl"], 0.97113, 0.005 * 0.97113);
    EXPECT_NEAR(summary["StCrossings"], 0.30085, 0.002 * 0.30085);
    if (!HasFailure())
        fs::remove_all(root);
}
