// The tutorials as a user runs them: Allrun on a copy outside the repository, with the applications
// put on PATH by etc/bashrc (mesh → uncontrolled flow → dfTrain → dfEval → plots), then Allclean
// brings the folder back to exactly the files it started with. Re100-quick runs unchanged, from the
// repository with its bashrc; Re100 (75 min as shipped) runs from an install (cmake --install) with
// the install's bashrc, from the plant tests' developed coarse flow with a tiny training plan, so
// that what is checked is its Allrun and its files.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <vector>

#include "../control/PlantCase.hpp"
#include "drl/DrlTraining.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

std::set<std::string> filesBelow(const fs::path& dir) {
    std::set<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            files.insert(fs::relative(e.path(), dir).string());
    return files;
}

/// A clean copy of `tutorial` (a folder of tutorials) in the temporary folder.
fs::path copyOfTutorial(const fs::path& tutorial) {
    // Per process: ctest runs this file's tests side by side, and other checkouts may run them too.
    const fs::path dir =
        fs::temp_directory_path() / ("dfdrl_tutorial_" + tutorial.parent_path().filename().string() + "_" +
                                     tutorial.filename().string() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(tutorial, dir, fs::copy_options::recursive);
    run((dir / "Allclean").string()); // the tutorial may have been run in place
    return dir;
}

/// Runs the copy's Allrun as the docs say: `. <bashrc> [args]` first, with neither DFDRL_BIN nor
/// a dfdrl on the PATH it starts from.
RunResult allrun(const fs::path& dir, const std::string& bashrc) {
    return run("env -u DFDRL_BIN PATH=/usr/bin:/bin bash -c '. " + bashrc + " && " +
               (dir / "Allrun").string() + "'");
}

/// A fresh install of this build into the temporary folder: the prefix.
fs::path installedPrefix() {
    const fs::path prefix = fs::temp_directory_path() / ("dfdrl_install_" + std::to_string(::getpid()));
    fs::remove_all(prefix);
    const RunResult r = run(std::string(DFDRL_CMAKE_COMMAND) + " --install " + DFDRL_BINARY_DIR +
                            " --prefix " + prefix.string());
    if (r.status != 0)
        throw std::runtime_error("cmake --install failed:\n" + r.output);
    return prefix;
}

/// What every tutorial's Allrun leaves: the logs, the training, the evaluation and the plots.
void expectWorkflowOutputs(const fs::path& dir, int episodes, const std::string& output) {
    for (const char* log : {"log.dfTrain", "log.dfEval", "log.dfPlot"})
        EXPECT_TRUE(fs::exists(dir / log)) << log << "\n" << output;
    EXPECT_EQ(dfdrl::readLearningCurve(dir / "training/learningCurve.dat").rows.size(),
              static_cast<std::size_t>(episodes));
    EXPECT_TRUE(fs::exists(dir / "training/policy"));
    EXPECT_NE(readFile(dir / "log.dfEval").find("drag reduction"), std::string::npos);
    for (const char* png : {"learning.png", "forces.png", "psd.png", "vorticity.png"})
        EXPECT_GT(fs::exists(dir / "plots" / png) ? fs::file_size(dir / "plots" / png) : 0u, 10000u) << png;
}

TEST(Re100QuickTutorial, AllrunRunsTheWholeWorkflowAndAllcleanRestoresTheCase) {
    const fs::path dir = copyOfTutorial(fs::path(DFDRL_SOURCE_DIR) / "tutorials/cylinder2D/Re100-quick");
    const std::set<std::string> before = filesBelow(dir);

    const RunResult r = allrun(dir, std::string(DFDRL_SOURCE_DIR) + "/etc/bashrc " + DFDRL_BINARY_DIR);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "5/U"));
    expectWorkflowOutputs(dir, 40, r.output);

    ASSERT_EQ(run((dir / "Allclean").string()).status, 0);
    EXPECT_EQ(filesBelow(dir), before);
    if (!HasFailure())
        fs::remove_all(dir);
}

/// The installed tutorial `name` as a user runs it on the coarse mesh (which stands in for its own), with a
/// training of two episodes of four actions: what is checked is its Allrun and its files.  Re100 starts from
/// the developed coarse flow (t = 4, its own plant's: it stands in for the uncontrolled run too); the others
/// run their uncontrolled flow to t = 4 themselves, since dfTrain refuses a state of another ν.  `endTime`,
/// `episodes`: the lines as shipped.
void expectInstalledTutorialRuns(const std::string& name, const std::string& endTime,
                                 const std::string& episodes) {
    const fs::path prefix = installedPrefix();
    const fs::path dir = copyOfTutorial(prefix / "share/dfdrl/tutorials/cylinder2D" / name);
    const std::set<std::string> before = filesBelow(dir);

    const fs::path& developed = developedCase();
    const std::vector<std::string> parts =
        name == "Re100" ? std::vector<std::string>{"constant/polyMesh", "4", "postProcessing"}
                        : std::vector<std::string>{"constant/polyMesh"};
    for (const std::string& part : parts)
        fs::copy(developed / part, dir / part, fs::copy_options::recursive);
    substituteInFile(dir / "system/controlDict", endTime, "endTime: 4 ");
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100", "actionsPerEpisode: 4");
    substituteInFile(dir / "constant/agentProperties", "\\[512, 512\\]", "[16, 16]");
    substituteInFile(dir / "constant/agentProperties", "batchSize: 512", "batchSize: 4");
    substituteInFile(dir / "constant/agentProperties", "warmupSteps: 1000", "warmupSteps: 4");
    substituteInFile(dir / "constant/agentProperties", episodes, "episodes: 2 ");

    const RunResult r = allrun(dir, (prefix / "share/dfdrl/etc/bashrc").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(dir / "log.cylinderMesh")) << "the mesh was there: Allrun must keep it";
    expectWorkflowOutputs(dir, 2, r.output);

    ASSERT_EQ(run((dir / "Allclean").string()).status, 0);
    EXPECT_EQ(filesBelow(dir), before);
    fs::remove_all(prefix);
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
}

} // namespace

TEST(Install, ThePythonModuleImportsWithTheInstallsBashrc) {
    if (!fs::exists(fs::path(DFDRL_BINARY_DIR) / "python/dfdrl"))
        GTEST_SKIP() << "built without the Python module (DFDRL_PYTHON=OFF)";
    const fs::path prefix = installedPrefix();
    const RunResult r =
        run("cd / && env -u DFDRL_BIN -u PYTHONPATH PATH=/usr/bin:/bin bash -c '. " +
            (prefix / "share/dfdrl/etc/bashrc").string() +
            " && /usr/bin/python3 -c \"import dfdrl; print(dfdrl.__file__, dfdrl.__version__)\"'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.rfind((prefix / "python/dfdrl/__init__.py").string() + " 0.1.0", 0), 0u) << r.output;
    fs::remove_all(prefix);
}

TEST(Re100Tutorial, AllrunFromAnInstallRunsTheWholeWorkflowAndAllcleanRestoresTheCase) {
    expectInstalledTutorialRuns("Re100", "endTime: 8 ", "episodes: 200 ");
}

// The higher Reynolds numbers of the paper's §4.3: the same workflow with their ν, Δt, action and plan.
TEST(Re500Tutorial, AllrunFromAnInstallRunsTheWholeWorkflowAndAllcleanRestoresTheCase) {
    expectInstalledTutorialRuns("Re500", "endTime: 20 ", "episodes: 400 ");
}

TEST(Re1000Tutorial, AllrunFromAnInstallRunsTheWholeWorkflowAndAllcleanRestoresTheCase) {
    expectInstalledTutorialRuns("Re1000", "endTime: 20 ", "episodes: 600 ");
}

// The pinball's Allrun as shipped (gmsh, gmshMesh, the uncontrolled run, dfTrain with three actions, dfEval,
// dfPlot) on a coarse mesh (the .geo's sizes × 4: 2 535 cells, Δt 0.02), to t = 200 (its wake deflected
// and oscillating), with a training of two episodes of four actions.
TEST(PinballTutorial, AllrunMeshesWithGmshTrainsThreeRotationsAndAllcleanRestoresTheCase) {
    if (run("command -v gmsh").status != 0)
        GTEST_SKIP() << "gmsh is not installed (etc/install-dependencies.sh installs it)";
    const fs::path dir = copyOfTutorial(fs::path(DFDRL_SOURCE_DIR) / "tutorials/pinball/Re100");
    const std::set<std::string> before = filesBelow(dir);
    substituteInFile(dir / "system/pinball.geo", "hWall = 0.03;", "hWall = 0.12;");
    substituteInFile(dir / "system/pinball.geo", "hWake = 0.08;", "hWake = 0.32;");
    substituteInFile(dir / "system/pinball.geo", "hFar = 0.6;", "hFar = 2.4;");
    substituteInFile(dir / "system/controlDict", "endTime: 300 ", "endTime: 200 ");
    substituteInFile(dir / "system/controlDict", "deltaT: 0.005 ", "deltaT: 0.02 ");
    substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 60 ", "actionsPerEpisode: 4 ");
    substituteInFile(dir / "constant/agentProperties", "\\[128, 128\\]", "[16, 16]");
    substituteInFile(dir / "constant/agentProperties", "batchSize: 128", "batchSize: 4");
    substituteInFile(dir / "constant/agentProperties", "warmupSteps: 300", "warmupSteps: 4");
    substituteInFile(dir / "constant/agentProperties", "episodes: 40 ", "episodes: 2 ");

    const RunResult r = allrun(dir, std::string(DFDRL_SOURCE_DIR) + "/etc/bashrc " + DFDRL_BINARY_DIR);
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* log : {"log.gmsh", "log.gmshMesh", "log.cylinderFoamDRL"})
        EXPECT_TRUE(fs::exists(dir / log)) << log;
    EXPECT_NE(readFile(dir / "log.gmshMesh").find("patch cylinderTop    wall"), std::string::npos)
        << readFile(dir / "log.gmshMesh");
    // The three rotation rates beside the forces, and an agent of three actions.
    const std::string forces = readFile(dir / "postProcessing/forceCoeffs/0/coefficient.dat");
    for (const char* column : {"omega_cylinderFront", "omega_cylinderTop", "omega_cylinderBottom"})
        EXPECT_NE(forces.find(column), std::string::npos) << column;
    EXPECT_NE(readFile(dir / "log.dfTrain")
                  .find("actuator 2  : 'bottom', signal 'bottom' on 1 rotatingWallVelocity"),
              std::string::npos)
        << readFile(dir / "log.dfTrain");
    expectWorkflowOutputs(dir, 2, r.output);

    ASSERT_EQ(run((dir / "Allclean").string()).status, 0);
    EXPECT_EQ(filesBelow(dir), before);
    if (!HasFailure())
        fs::remove_all(dir);
}

TEST(Re100QuickTutorial, AllrunWithoutApplicationsSaysWhereToFindThemInOneLine) {
    const fs::path dir = copyOfTutorial(fs::path(DFDRL_SOURCE_DIR) / "tutorials/cylinder2D/Re100-quick");
    const RunResult r = run("env -u DFDRL_BIN PATH=/usr/bin:/bin " + (dir / "Allrun").string());
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.output, "Allrun: no dfdrl applications: source <dfdrl>/etc/bashrc or set DFDRL_BIN\n");
    EXPECT_FALSE(fs::exists(dir / "constant/polyMesh"));
    if (!HasFailure())
        fs::remove_all(dir);
}

// The higher-Re tutorials' time steps hold with the jets blowing (docs/validation.md, "With the jets the time
// step must be smaller"): from the developed flow at t = 10 on gridII, one round of the tutorial's two flows
// with every action random (warm-up), full amplitude included.  At Re 500 with the paper's 5e-4 this diverged
// at the lower jet within a time unit.  Measured 204 s (Re 500) and 304 s (Re 1000) on a loaded machine:
// label validation.
namespace {

void expectRandomJetsRunAnEpisode(const std::string& name) {
    const fs::path dir = copyOfTutorial(fs::path(DFDRL_SOURCE_DIR) / "tutorials/cylinder2D" / name);
    substituteInFile(dir / "system/controlDict", "endTime: 20 ", "endTime: 10 ");
    substituteInFile(dir / "constant/agentProperties", "warmupSteps: 1000", "warmupSteps: 100000");
    substituteInFile(dir / "constant/agentProperties", "episodes: [0-9]+ ", "episodes: 2 ");
    for (const char* app : {"cylinderMesh", "cylinderFoamDRL", "dfTrain"}) {
        const RunResult r = run((binDir / app).string() + " -case " + dir.string());
        ASSERT_EQ(r.status, 0) << app << "\n" << r.output;
    }
    EXPECT_EQ(dfdrl::readLearningCurve(dir / "training/learningCurve.dat").rows.size(), 2u);
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
}

} // namespace

TEST(ValidationRe500Tutorial, RandomJetsRunAnEpisodeAtItsTimeStep) {
    expectRandomJetsRunAnEpisode("Re500");
}
TEST(ValidationRe1000Tutorial, RandomJetsRunAnEpisodeAtItsTimeStep) {
    expectRandomJetsRunAnEpisode("Re1000");
}
