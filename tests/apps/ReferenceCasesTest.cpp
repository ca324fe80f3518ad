// The reference cases' committed trainings (cases/<case>/results/<entry>/) against the settings their
// case gives each entry now: the case's tutorial, its overrides/ and its probeSweepDict.  A change of a
// tutorial or an override that the committed results did not run with would make the case's Allrun
// refuse them; it fails here first, naming the case, the entry, the file and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <regex>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

TEST(ReferenceCases, CommittedResultsHaveTheSettingsTheirCasesGiveNow) {
    const fs::path source(DFDRL_SOURCE_DIR);
    const fs::path root = fs::temp_directory_path() / ("dfdrl_referenceCases_" + std::to_string(::getpid()));
    fs::remove_all(root);
    int cases = 0;
    for (const auto& item : fs::directory_iterator(source / "cases")) {
        const fs::path c = item.path();
        if (!fs::exists(c / "overrides/system/probeSweepDict") || !fs::is_directory(c / "results"))
            continue;
        int committed = 0;
        for (const auto& entry : fs::directory_iterator(c / "results"))
            committed += fs::exists(entry.path() / "result.dat");
        if (committed == 0)
            continue;
        SCOPED_TRACE(c.filename().string());
        // the tutorial the case is made from, as its Allrun names it to runSweep.sh (Re100 without a name)
        std::smatch tutorial;
        const std::string allrun = readFile(c / "Allrun");
        ASSERT_TRUE(std::regex_search(allrun, tutorial,
                                      std::regex(R"re(runSweep\.sh" "\$\(dirname "\$0"\)" ?(Re[0-9]+)?)re")))
            << allrun;
        const fs::path copy = root / c.filename();
        fs::create_directories(copy);
        for (const char* part : {"overrides", "results"})
            fs::copy(c / part, copy / part, fs::copy_options::recursive);
        const RunResult r =
            run((source / "cases/prepareRun.sh").string() + " -dictionariesOnly " + copy.string() + " " +
                tutorial[1].str() + " && " + (source / "cases/sweepResults.sh").string() + " restore " +
                copy.string() + " && " + (binDir / "probeSweep").string() + " -case " +
                (copy / "run").string() + " -collect -noBanner");
        ASSERT_EQ(r.status, 0) << r.output;
        // every committed entry is an entry of the sweep now, and tabulated
        EXPECT_NE(r.output.find("probeSweep: " + std::to_string(committed) + " of "), std::string::npos)
            << r.output;
        ++cases;
    }
    EXPECT_GE(cases, 5) << "the reference cases with committed results were not found";
    fs::remove_all(root);
}
