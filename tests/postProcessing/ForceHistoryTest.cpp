// Reading force histories back (lib/postProcessing/ForceHistory.hpp): columns by header name,
// the merge of restarted runs, and errors that name file:line.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include <filesystem>
#include <fstream>

#include "core/Error.hpp"
#include "postProcessing/ForceHistory.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;
namespace fs = std::filesystem;

namespace {

const std::string header = "# Force coefficients\n"
                           "# magUInf : 1.5\n"
                           "# lRef    : 0.1\n"
                           "# \n";

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("dfdrl_forceHistory_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
}

/// Rows t = t0, t0 + dt, … (n of them) with Cd = cd(t), Cl = 10 t.
std::string rows(double t0, double dt, int n, double cdOffset) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        const double t = t0 + i * dt;
        s += fmt::format("{:.10g}\t{:.10g}\t{:.10g}\t0\t0\t0\t0\n", t, cdOffset + t, 10 * t);
    }
    return s;
}

} // namespace

TEST(ForceHistory, ReadsColumnsByNameAndHeaderMetadata) {
    const fs::path dir = freshDir("byName");
    // A later version's column order, with an added Qstar column before Cd.
    const fs::path file = writeText(dir / "coefficient.dat", header + "# Time\tQstar\tCd\tCl\n"
                                                                      "0\t0.5\t3.1\t0.2\n"
                                                                      "0.01\t0.6\t3.2\t-0.1\n"
                                                                      "\n"
                                                                      "0.02\t0.7\t3.3\t0.4\n");
    const ForceHistory h = ForceHistory::readFile(file);
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h.columnNames(), (std::vector<std::string>{"Qstar", "Cd", "Cl"}));
    EXPECT_EQ(h.time(), (std::vector<double>{0.0, 0.01, 0.02}));
    EXPECT_EQ(h.column("Cd"), (std::vector<double>{3.1, 3.2, 3.3}));
    EXPECT_EQ(h.column("Cl"), (std::vector<double>{0.2, -0.1, 0.4}));
    EXPECT_EQ(h.column("Qstar"), (std::vector<double>{0.5, 0.6, 0.7}));
    EXPECT_EQ(h.metadataNumber("magUInf"), 1.5);
    EXPECT_EQ(h.metadataNumber("lRef"), 0.1);
    EXPECT_FALSE(h.metadataNumber("Aref"));

    const ForceHistory w = h.window(0.005, 0.02);
    EXPECT_EQ(w.time(), (std::vector<double>{0.01, 0.02}));
    EXPECT_EQ(w.column("Cd"), (std::vector<double>{3.2, 3.3}));
    EXPECT_NE(errorOf<Error>([&] { h.window(1.0, 2.0); }).find("no samples in the window [1, 2]"),
              std::string::npos);
}

TEST(ForceHistory, MissingColumnNamesFileAndHeaderLine) {
    const fs::path dir = freshDir("missing");
    const fs::path file = writeText(dir / "coefficient.dat", header + "# Time\tCd\n0\t3.1\n0.1\t3.2\n");
    const ForceHistory h = ForceHistory::readFile(file);
    const std::string message = errorOf<Error>([&] { h.column("Cl"); });
    EXPECT_NE(message.find(file.string() + ":5: no column 'Cl' (columns: Time Cd)"), std::string::npos)
        << message;
    EXPECT_THROW(h.requireColumns({"Cd", "Cl"}), InputError);
    EXPECT_NO_THROW(h.requireColumns({"Cd"}));

    const fs::path noTime = writeText(dir / "noTime.dat", "# t\tCd\n0\t3.1\n");
    EXPECT_NE(errorOf<Error>([&] {
                  ForceHistory::readFile(noTime);
              }).find("noTime.dat:1: the header names no 'Time' column"),
              std::string::npos);
}

TEST(ForceHistory, MalformedRowsNameFileAndLine) {
    const fs::path dir = freshDir("malformed");
    const fs::path notNumber = writeText(dir / "a.dat", "# Time\tCd\tCl\n0\t3.1\t0\n0.1\tabc\t0\n");
    std::string m = errorOf<Error>([&] { ForceHistory::readFile(notNumber); });
    EXPECT_NE(m.find("a.dat:3: 'abc' (column Cd) is not a number"), std::string::npos) << m;

    const fs::path shortRow = writeText(dir / "b.dat", "# Time\tCd\tCl\n0\t3.1\t0\n0.1\t3.2\n0.2\t3.3\t0\n");
    m = errorOf<Error>([&] { ForceHistory::readFile(shortRow); });
    EXPECT_NE(m.find("b.dat:3: the row has 2 values but the header (line 1) names 3 columns"),
              std::string::npos)
        << m;

    const fs::path backwards = writeText(dir / "c.dat", "# Time\tCd\tCl\n0.1\t3.1\t0\n0.1\t3.2\t0\n");
    m = errorOf<Error>([&] { ForceHistory::readFile(backwards); });
    EXPECT_NE(m.find("c.dat:3: time 0.1 does not follow"), std::string::npos) << m;

    const fs::path noHeader = writeText(dir / "d.dat", "0\t3.1\t0\n");
    m = errorOf<Error>([&] { ForceHistory::readFile(noHeader); });
    EXPECT_NE(m.find("d.dat:1: data before a header line"), std::string::npos) << m;

    EXPECT_THROW(ForceHistory::readFile(dir / "absent.dat"), IOError);
}

TEST(ForceHistory, IncompleteLastRowOfAKilledRunIsDropped) {
    const fs::path dir = freshDir("killed");
    const fs::path file =
        writeText(dir / "coefficient.dat", "# Time\tCd\tCl\n0\t3.1\t0\n0.1\t3.2\t0.5\n0.2\t3.");
    const ForceHistory h = ForceHistory::readFile(file);
    EXPECT_EQ(h.time(), (std::vector<double>{0.0, 0.1}));
}

TEST(ForceHistory, RestartsAreMergedByTimeLaterStartOverriding) {
    const fs::path dir = freshDir("restart");
    const std::string columns = "# Time\tCd\tCl\tCd_p\tCd_v\tCl_p\tCl_v\n";
    writeText(dir / "postProcessing/forceCoeffs/0/coefficient.dat",
              header + columns + rows(0.0, 0.1, 11, 3.0));
    // Restarted from t = 0.5 (and the first run had gone on to 1): its rows replace t > 0.5; the
    // sample at 0.5, which a restart does not write again, is the first run's.
    writeText(dir / "postProcessing/forceCoeffs/0.5/coefficient.dat",
              header + columns + rows(0.6, 0.1, 10, 5.0));
    // Outputs of the post-processing utilities are not start times.
    writeText(dir / "postProcessing/forceCoeffs/spectrum/psd.dat", "# f\tSt\tPSD_Cd\tPSD_Cl\n0\t0\t0\t0\n");
    writeText(dir / "postProcessing/forceCoeffs/summary.dat", "# key\tvalue\nmeanCd\t3\n");

    const ForceHistory h = ForceHistory::readFunctionObject(dir);
    ASSERT_EQ(h.size(), 6u + 10u); // 0 … 0.5 from the first run, 0.6 … 1.5 from the restart
    EXPECT_EQ(h.sources().size(), 2u);
    for (std::size_t i = 0; i < h.size(); ++i) {
        const double t = h.time()[i];
        if (i > 0) {
            EXPECT_GT(t, h.time()[i - 1]);
        }
        EXPECT_NEAR(h.column("Cd")[i], (t < 0.55 ? 3.0 : 5.0) + t, 1e-12) << "t = " << t;
        EXPECT_NEAR(h.column("Cl")[i], 10 * t, 1e-12);
    }
    EXPECT_NEAR(h.time()[5], 0.5, 1e-12);
    EXPECT_NEAR(h.time()[6], 0.6, 1e-12);
}

TEST(ForceHistory, RestartWithAnAddedColumnKeepsTheCommonOnes) {
    const fs::path dir = freshDir("addedColumn");
    const fs::path first = writeText(dir / "postProcessing/forceCoeffs/0/coefficient.dat",
                                     "# Time\tCd\tCl\n0\t3\t0\n0.1\t3\t0\n");
    writeText(dir / "postProcessing/forceCoeffs/0.1/coefficient.dat",
              "# Time\tCd\tCl\tQstar\n0.1\t4\t1\t0.5\n0.2\t4\t1\t0.5\n");
    const ForceHistory h = ForceHistory::readFunctionObject(dir);
    EXPECT_EQ(h.time(), (std::vector<double>{0.0, 0.1, 0.2}));
    EXPECT_EQ(h.column("Cd"), (std::vector<double>{3.0, 4.0, 4.0}));
    EXPECT_EQ(h.columnNames(), (std::vector<std::string>{"Cd", "Cl"}));
    const std::string m = errorOf<Error>([&] { h.column("Qstar"); });
    EXPECT_NE(m.find(first.string() + ":1: no column 'Qstar'"), std::string::npos) << m;
}

TEST(ForceHistory, NoHistoryNamesTheExpectedFile) {
    const fs::path dir = freshDir("none");
    const std::string m = errorOf<Error>([&] { ForceHistory::readFunctionObject(dir, "forces"); });
    EXPECT_NE(m.find((dir / "postProcessing/forces/0/coefficient.dat").string()), std::string::npos) << m;
}
