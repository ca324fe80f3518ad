// Working outside the repository: etc/bashrc puts the applications on PATH from any folder, and a
// copied build tree's binaries run with the copy's library (their RPATH is $ORIGIN-relative).
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "../apps/AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

const std::string bashrc = std::string(DFDRL_SOURCE_DIR) + "/etc/bashrc " + DFDRL_BINARY_DIR;

/// `commands` in a bash started from / with a PATH that holds no dfdrl.
RunResult inCleanBash(const std::string& commands) {
    return run("cd / && env -u DFDRL_BIN -u DFDRL_DIR -u PYTHONPATH PATH=/usr/bin:/bin bash -c '" + commands +
               "'");
}

} // namespace

TEST(Bashrc, FromAnyFolderPutsTheApplicationsOnPathOnceWhenSourcedTwice) {
    const RunResult r = inCleanBash(". " + bashrc + " && . " + bashrc +
                                    " && echo \"$DFDRL_DIR\" && echo \"$DFDRL_BIN\" && "
                                    "echo \"$PATH\" && command -v cylinderFoamDRL");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string bin = fs::canonical(binDir).string();
    EXPECT_EQ(r.output, fs::canonical(DFDRL_SOURCE_DIR).string() + "\n" + bin + "\n" + bin +
                            ":/usr/bin:/bin\n" + bin + "/cylinderFoamDRL\n");
}

TEST(Bashrc, ReplacesAnotherBuildsBinOnPath) {
    const RunResult r =
        inCleanBash("DFDRL_BIN=/old/bin; PATH=/usr/bin:/old/bin:/bin; . " + bashrc + " && echo \"$PATH\"");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, fs::canonical(binDir).string() + ":/usr/bin:/bin\n");
}

TEST(Bashrc, PutsThePythonModuleOnPythonPathInPlaceOfAnotherBuilds) {
    const fs::path python = fs::path(DFDRL_BINARY_DIR) / "python";
    if (!fs::exists(python / "dfdrl"))
        GTEST_SKIP() << "built without the Python module (DFDRL_PYTHON=OFF)";
    const RunResult r = inCleanBash(
        "DFDRL_BIN=/old/bin; export PYTHONPATH=/old/python:/mine; . " + bashrc + " && . " + bashrc +
        " && echo \"$PYTHONPATH\" && "
        "/usr/bin/python3 -c \"import dfdrl; print(dfdrl.FlowControlEnv.__name__)\"");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, fs::canonical(python).string() + ":/mine\nFlowControlEnv\n");
}

TEST(Bashrc, WithoutApplicationsSaysSoAndLeavesPathAlone) {
    const RunResult r = inCleanBash(". " + std::string(DFDRL_SOURCE_DIR) +
                                    "/etc/bashrc /nonexistent; "
                                    "echo \"status $? PATH $PATH\"");
    EXPECT_EQ(r.output,
              "dfdrl: no applications in /nonexistent/bin: build them (etc/build.sh) or give the build "
              "folder\nstatus 1 PATH /usr/bin:/bin\n");
}

TEST(BuildTree, ACopiedBuildTreesApplicationsRunWithTheCopysLibrary) {
    const fs::path copy = fs::temp_directory_path() / ("dfdrl_movedBuild_" + std::to_string(::getpid()));
    fs::remove_all(copy);
    fs::create_directories(copy);
    for (const char* part : {"bin", "lib"})
        fs::copy(fs::path(DFDRL_BINARY_DIR) / part, copy / part, fs::copy_options::recursive);

    const RunResult help = run((copy / "bin/cylinderMesh").string() + " -help");
    EXPECT_EQ(help.status, 0) << help.output;
    EXPECT_NE(help.output.find("Usage: cylinderMesh"), std::string::npos) << help.output;
    const RunResult ldd = run("ldd " + (copy / "bin/cylinderMesh").string() + " | grep libdfdrl");
    EXPECT_NE(ldd.output.find((copy / "bin/../lib/libdfdrl.so").string()), std::string::npos) << ldd.output;
    fs::remove_all(copy);
}
