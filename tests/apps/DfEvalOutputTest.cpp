// dfEval's -output: it refuses folders the case owns (or that contain it) and folders it did not
// make, exits non-zero naming the folder, and leaves them as they were.
#include <gtest/gtest.h>

#include <unistd.h>

#include "AppTestSupport.hpp"

namespace fs = std::filesystem;
using namespace dfdrl::test;

TEST(DfEvalOutput, RefusesToReplaceWhatTheCaseOwns) {
    const fs::path parent = fs::temp_directory_path() / ("dfdrl_dfEvalOutput_" + std::to_string(::getpid()));
    fs::remove_all(parent);
    const fs::path dir = parent / "case";
    fs::create_directories(parent);
    fs::copy(re100Tutorial, dir, fs::copy_options::recursive);
    fs::create_directories(dir / "training");
    std::ofstream(dir / "training/policy") << "a policy\n";
    fs::copy(dir / "0", dir / "5", fs::copy_options::recursive);
    std::ofstream(parent / "elsewhere.txt") << "keep\n";

    const std::vector<fs::path> precious = {dir / "system/controlDict",
                                            dir / "constant/controlProperties",
                                            dir / "0/U",
                                            dir / "5/U",
                                            dir / "training/policy",
                                            parent / "elsewhere.txt"};
    for (const fs::path& out : {parent, dir, dir / "training", dir / "constant", dir / "5", dir / "system"}) {
        const RunResult r =
            run((binDir / "dfEval").string() + " -case " + dir.string() + " -output " + out.string());
        EXPECT_NE(r.status, 0) << out;
        EXPECT_NE(r.output.find("-output '" + out.string() + "'"), std::string::npos) << r.output;
        for (const fs::path& f : precious)
            EXPECT_TRUE(fs::exists(f)) << f << " after -output " << out;
    }
}
