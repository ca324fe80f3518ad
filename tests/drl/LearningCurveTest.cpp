// training/learningCurve.dat counts episodes from 1, as dfTrain's log does; the files of earlier
// versions (from 0) still read, renumbered.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "drl/DrlTraining.hpp"

using namespace dfdrl;
namespace fs = std::filesystem;

namespace {

fs::path writeCurve(const std::string& name, const std::string& text) {
    const fs::path file =
        fs::temp_directory_path() / ("dfdrl_learningCurve_" + name + std::to_string(::getpid()));
    std::ofstream(file) << text;
    return file;
}

const char* columns =
    "# episode\tenvironment\tenvSteps\treturn\tCd\tCl\tstdCl\tmeanAbsCl\tdragReduction\twallTime\n";

} // namespace

TEST(LearningCurve, OldFilesCountingFromZeroAreRenumbered) {
    const fs::path file =
        writeCurve("old", std::string("# DF-DRL training (dfTrain): one row per episode\n") + columns +
                              "0\t0\t4\t-1.5\t3.2\t0.1\t0.5\t0.4\t1.2\t3.0\n"
                              "1\t1\t4\t-1.4\t3.1\t0.1\t0.5\t0.4\t2.1\t3.0\n");
    const LearningCurve curve = readLearningCurve(file);
    ASSERT_EQ(curve.rows.size(), 2u);
    EXPECT_EQ(curve.rows[0][0], 1.0);
    EXPECT_EQ(curve.rows[1][0], 2.0);
    EXPECT_EQ(curve.lines[1], "2\t1\t4\t-1.4\t3.1\t0.1\t0.5\t0.4\t2.1\t3.0");
}

TEST(LearningCurve, FilesCountingFromOneReadAsWritten) {
    const fs::path file = writeCurve("new", std::string("# episodes : counted from 1\n") + columns +
                                                "1\t0\t4\t-1.5\t3.2\t0.1\t0.5\t0.4\t1.2\t3.0\n");
    const LearningCurve curve = readLearningCurve(file);
    ASSERT_EQ(curve.rows.size(), 1u);
    EXPECT_EQ(curve.rows[0][0], 1.0);
    EXPECT_EQ(curve.lines[0], "1\t0\t4\t-1.5\t3.2\t0.1\t0.5\t0.4\t1.2\t3.0");
}
