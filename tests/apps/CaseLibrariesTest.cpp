// controlDict's `libs`: a case names a library of its own (tests/plugins/StepCounterLibrary.cpp), the
// flow solver loads it before reading the rest of the case, and what it registers is chosen by name
// like the built-in types; a library that cannot be loaded is an error at the key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

namespace {

/// The coarse tutorial to t = 0.2 (400 steps) with a `stepCounter` function object and controlDict's `libs`.
fs::path caseWithLibrary(const std::string& name, const std::string& libs) {
    RunResult mesh;
    const fs::path dir = coarseTutorialCopy(name, mesh);
    EXPECT_EQ(mesh.status, 0) << mesh.output;
    substituteInFile(dir / "system/controlDict", "endTime: 8 ", "endTime: 0.2 ");
    std::ofstream(dir / "system/controlDict", std::ios::app) << "  counter:\n    type: stepCounter\n"
                                                             << (libs.empty() ? "" : "libs: " + libs + "\n");
    return dir;
}

} // namespace

TEST(CaseLibraries, TheSolverLoadsTheLibrariesOfControlDictAndUsesWhatTheyRegister) {
    for (const std::string spelling : {"[dfdrlTestStepCounter]", "[libdfdrlTestStepCounter.so]"}) {
        const fs::path dir = caseWithLibrary("caseLibraries", spelling);
        const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
        ASSERT_EQ(r.status, 0) << r.output;
        const std::string steps = readFile(dir / "postProcessing/counter/0/steps.dat");
        std::istringstream in(steps);
        std::vector<std::string> rows;
        for (std::string line; std::getline(in, line);)
            if (!line.empty() && line[0] != '#')
                rows.push_back(line);
        // one row per execute, counted 1, 2, …: the initial state and each of the steps the log reports
        ASSERT_GE(rows.size(), 2u) << steps;
        EXPECT_EQ(rows.back().substr(rows.back().find('\t') + 1), std::to_string(rows.size())) << steps;
        EXPECT_NE(r.output.find(std::to_string(rows.size() - 1) + " steps in"), std::string::npos)
            << r.output;
    }
}

TEST(CaseLibraries, ALibraryThatCannotBeLoadedIsAnErrorAtTheKey) {
    const fs::path dir = caseWithLibrary("caseLibrariesMissing", "[dfdrlNoSuchLibrary]");
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("system/controlDict:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(":libs: cannot load the library libdfdrlNoSuchLibrary.so"), std::string::npos)
        << r.output;
    // without `libs` the type is unknown, as any misspelt one
    const fs::path plain = caseWithLibrary("caseLibrariesNone", "");
    const RunResult unknown = run((binDir / "cylinderFoamDRL").string() + " -case " + plain.string());
    EXPECT_NE(unknown.status, 0);
    EXPECT_NE(unknown.output.find("unknown function object type 'stepCounter'"), std::string::npos)
        << unknown.output;
}
