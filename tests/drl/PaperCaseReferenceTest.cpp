// The paper's case (one jet pair, one action) to the last digit: reference numbers measured with
// the code before the actuators became a list (main at 9cda5b9, issue 16; GCC 12, Release, x86-64:
// another compiler or CPU may round differently, then re-measure with that commit), asserted here
// so that any change to how actions reach the jets that alters the single-actuator case fails.
// The environment episode's hexadecimal numbers were re-measured on 2026-12-25, when the flow
// solver's face sums changed their order of addition (the commit that changed this comment; the
// other tests' 10 digits did not move); both forms still give the same bits.
// Doubles are compared as hexadecimal floats (every bit); the applications' files as the text they
// write (the written amplitudes are the shortest text that reads back to the same double).
//
// Covered: the RL environment (rewards, forces, Q*, amplitude, observation of a fixed episode),
// cylinderFoamDRL with an open-loop law (the jets' written amplitude and the force file), and a
// short dfTrain (learning curve, evaluation) whose policy dfEval then runs; each with the jets as
// the tutorials give them (`actuation`) and as a list of one actuator (`actuators`).
#include <gtest/gtest.h>

#include <optional>
#include <regex>

#include "../BuildFingerprint.hpp"
#include "../control/PlantCase.hpp"
#include "drl/FlowControlEnvironment.hpp"

using namespace dfdrl;
using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

std::string hex(double x) {
    return fmt::format("{:a}", x);
}

/// The rows of training/<file> without their wall-time column.
std::vector<std::string> rowsWithoutWallTime(const fs::path& file) {
    std::istringstream in(readFile(file));
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#')
            rows.push_back(line.substr(0, line.rfind('\t')));
    return rows;
}

/// The `amplitude` entry of patch `patch` in the field file `U`.
std::string writtenAmplitude(const fs::path& U, const std::string& patch) {
    const std::string text = readFile(U);
    std::smatch m;
    const std::regex entry(patch + "\\s*\\{[^}]*amplitude\\s+([^;]+);");
    return std::regex_search(text, m, entry) ? m[1].str() : "(none)";
}

/// A copy of the developed coarse case, its jets given as `actuation` or as a one-actuator `actuators` list.
fs::path referenceCase(const std::string& name, bool listForm) {
    const fs::path dir = copyOfDevelopedCase(name + (listForm ? "List" : ""));
    if (listForm)
        replaceActuation(
            dir, "actuators:\n  - name: jets\n    signal: jet\n    maxAmplitude: 1.5\n    smoothing: 0.1\n"
                 "actionInterval: 0.025\n");
    EXPECT_EQ(readFile(dir / "constant/controlProperties").find("actuation:") == std::string::npos, listForm);
    return dir;
}

const bool forms[] = {false, true};

/// Removes a test's case unless the test failed (then it is kept to look at).
void removeUnlessFailed(const fs::path& dir) {
    if (!::testing::Test::HasFailure())
        fs::remove_all(dir);
}

RunResult app(const std::string& name, const fs::path& dir, const std::string& options = "") {
    return run((binDir / name).string() + " -case " + dir.string() + " " + options);
}

// The build that measured the numbers below (tests/BuildFingerprint.hpp); another one skips.
const char* const referenceBuild = "build 12.2.0 avx512f 1 fma 1";
/// Why this build cannot be held to the reference's bits, or nothing when it is the reference's.
std::optional<std::string> otherBuild() {
    if (buildFingerprint() == referenceBuild)
        return std::nullopt;
    return fmt::format(
        "the reference was measured by '{}', this is '{}': its last bits need not be this build's",
        referenceBuild, buildFingerprint());
}

} // namespace

TEST(PaperCaseReference, EnvironmentEpisodeIsBitForBitTheSame) {
    if (const auto why = otherBuild())
        GTEST_SKIP() << *why;
    for (const bool listForm : forms) {
        SCOPED_TRACE(listForm ? "actuators" : "actuation");
        const fs::path dir = referenceCase("referenceEpisode", listForm);
        FlowControlEnvironment env(dir);
        env.reset();
        const std::vector<double> actions{0.9, -0.6, 0.3, -1.0, 0.5, 0.0};
        std::vector<std::string> got;
        Eigen::VectorXd last;
        for (double a : actions) {
            const rl::StepResult r = env.step(Eigen::VectorXd::Constant(1, a));
            got.push_back(fmt::format("{} {} {} {} {}", hex(r.reward), hex(r.info.at("Cd")),
                                      hex(r.info.at("Cl")), hex(r.info.at("Qstar")),
                                      hex(r.info.at("amplitude"))));
            last = r.observation;
        }
        // reward, C_D, C_L, Q* and amplitude of each action
        const std::vector<std::string> expected{
            "-0x1.2d4fbbf9c0324p-4 0x1.9cb83be223aa1p+1 "
            "-0x1.f9d46163a32d4p-4 0x1.400a87088c8ebp-4 0x1.57d1a0800b9efp+0",
            "-0x1.44ccbae34aeffp-2 0x1.a16a0853a9f79p+1 "
            "0x1.18b3a579efae2p+1 -0x1.a76c3344026e4p-5 -0x1.c6e196fdde3cfp-1",
            "-0x1.8e95ce27f896ep-4 0x1.9f0eda744a872p+1 "
            "-0x1.6d257040a1827p-3 0x1.a65b676c8bcb7p-6 0x1.c5bc86a2bcd9ap-2",
            "-0x1.8c861b1f68b64p-3 0x1.983645f86db41p+1 "
            "0x1.ad1a48c39c2bap+0 -0x1.630e9bc5be0c2p-4 -0x1.7d6fb3be8a296p+0",
            "-0x1.d67ecebb3fca1p-4 0x1.92abdbf92b649p+1 "
            "-0x1.525230028f63cp+0 0x1.5ff104c6aa3abp-5 0x1.7a16dacb9e7b9p-1",
            "0x1.587167851c716p-6 0x1.918b07c032944p+1 "
            "-0x1.a03962856a21dp-5 0x1.d056fbe34f2cap-13 0x1.f2d69b4b23635p-9"};
        EXPECT_EQ(got, expected);
        ASSERT_EQ(last.size(), 1);
        EXPECT_EQ(hex(last[0]), "-0x1.30dba5a642044p-2");
        removeUnlessFailed(dir);
    }
}

TEST(PaperCaseReference, OpenLoopRunIsBitForBitTheSame) {
    if (const auto why = otherBuild())
        GTEST_SKIP() << *why;
    for (const bool listForm : forms) {
        SCOPED_TRACE(listForm ? "actuators" : "actuation");
        const fs::path dir = referenceCase("referenceSinusoid", listForm);
        substituteInFile(dir / "system/controlDict", "endTime: 4", "endTime: 4.1");
        substituteInFile(dir / "constant/controlProperties", "type: none",
                         "type: sinusoid\n  amplitude: 1.0\n  frequency: 3.0");
        const RunResult r = app("cylinderFoamDRL", dir);
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_EQ(writtenAmplitude(dir / "4.1/U", "jet1"), "0.9867580164929586");
        EXPECT_EQ(writtenAmplitude(dir / "4.1/U", "jet2"), "0.9867580164929586");
        EXPECT_EQ(lastDataLine(dir / "postProcessing/forceCoeffs/4/coefficient.dat"),
                  "4.1\t3.277434559\t-0.5016938901\t2.543274603\t0.7341599556\t-0.5254827146\t0.02378882448\t"
                  "0.05740725436\t-0.05740725436");
        removeUnlessFailed(dir);
    }
}

TEST(PaperCaseReference, ShortTrainingAndItsEvaluationAreTheSame) {
    if (const auto why = otherBuild())
        GTEST_SKIP() << *why;
    for (const bool listForm : forms) {
        SCOPED_TRACE(listForm ? "actuators" : "actuation");
        const fs::path dir = referenceCase("referenceTraining", listForm);
        substituteInFile(dir / "constant/controlProperties", "actionsPerEpisode: 100",
                         "actionsPerEpisode: 4");
        std::ofstream(dir / "constant/agentProperties") << shortTrainingAgent;
        const RunResult train = app("dfTrain", dir);
        ASSERT_EQ(train.status, 0) << train.output;
        const std::vector<std::string> curve{
            "1\t0\t8\t-0.64789665\t3.2703128\t0.19614328\t0.81214225\t0.69586351\t-3.38754",
            "2\t1\t8\t-0.61103241\t3.1925564\t1.2336104\t1.1391784\t1.3824708\t-0.929358",
            "3\t0\t16\t-0.5881755\t3.1897863\t1.15033\t1.276805\t1.4627746\t-0.841782",
            "4\t1\t16\t-0.50315839\t3.2128836\t0.69899875\t1.5273635\t1.0362082\t-1.57198"};
        EXPECT_EQ(rowsWithoutWallTime(dir / "training/learningCurve.dat"), curve);
        const std::vector<std::string> evaluation{
            "4\t16\t-0.49728752\t3.2239949\t0.63486363\t0.31106609\t0.6383338\t-1.92325"};
        EXPECT_EQ(rowsWithoutWallTime(dir / "training/evaluation.dat"), evaluation);

        const RunResult eval = app("dfEval", dir, "-actions 2");
        ASSERT_EQ(eval.status, 0) << eval.output;
        EXPECT_EQ(writtenAmplitude(dir / "evaluation/4.05/U", "jet1"), "0.2555665755543888");
        EXPECT_EQ(lastDataLine(dir / "evaluation/postProcessing/forceCoeffs/4/coefficient.dat"),
                  "4.05\t3.238983715\t0.8248592123\t2.546181439\t0.6928022761\t0.7204038504\t0.1044553619\t"
                  "0.01486826067\t-0.01486826067");
        removeUnlessFailed(dir);
    }
}
