#include <chrono>

#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include "io/Dictionary.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;

namespace {
const char* controlDict = R"(application: cylinderFoamDRL
deltaT: 5.0e-4
endTime: 1
solvers:
  p:
    solver: cholmod
list: [1, 2, 3]
point: [0.2, 0.2]
)";
} // namespace

TEST(Dictionary, ReadsTypedValues) {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    EXPECT_EQ(d.get<std::string>("application"), "cylinderFoamDRL");
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 5e-4);
    EXPECT_EQ(d.get<int>("endTime"), 1);
    EXPECT_EQ(d.subDict("solvers").subDict("p").get<std::string>("solver"), "cholmod");
    EXPECT_EQ(d.get<std::vector<int>>("list"), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.get<Vector>("point"), Vector(0.2, 0.2, 0.0));
    EXPECT_EQ(d.getOr<int>("writeInterval", 7), 7);
    EXPECT_NO_THROW(d.checkAllRead());
}

TEST(Dictionary, MissingKeyNamesFileLineAndKey) {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    const std::string m = errorOf([&] { d.subDict("solvers").subDict("p").get<double>("tolerance"); });
    EXPECT_NE(m.find("system/controlDict:5:solvers.p.tolerance"), std::string::npos) << m;
    EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(Dictionary, WrongTypeIsAnError) {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    const std::string m = errorOf([&] { d.get<double>("application"); });
    EXPECT_NE(m.find("system/controlDict:1:application"), std::string::npos) << m;
    EXPECT_NE(m.find("expected a number"), std::string::npos) << m;
    EXPECT_THROW(d.get<Vector>("solvers"), InputError);
}

TEST(Dictionary, UnreadKeyIsATypoWithSuggestion) {
    const Dictionary d = Dictionary::fromString("deltaT: 1\nendTyme: 2\n", "system/controlDict");
    d.get<double>("deltaT");
    d.getOr<double>("endTime", 1.0);
    const std::string m = errorOf([&] { d.checkAllRead(); });
    EXPECT_NE(m.find("system/controlDict:2:endTyme"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'endTime'"), std::string::npos) << m;
}

TEST(Dictionary, ChoicesAndRanges) {
    const Dictionary d = Dictionary::fromString("scheme: linaer\nalpha: 1.5\n", "f");
    const std::string m = errorOf([&] { d.getChoice("scheme", {"linear", "upwind"}); });
    EXPECT_NE(m.find("did you mean 'linear'"), std::string::npos) << m;
    EXPECT_NE(m.find("linear, upwind"), std::string::npos) << m;
    EXPECT_THROW(d.getInRange("alpha", 0.0, 1.0), InputError);
    EXPECT_DOUBLE_EQ(d.getInRange("alpha", 0.0, 2.0), 1.5);
}

TEST(Dictionary, SyntaxErrorNamesLine) {
    const std::string m = errorOf([] { Dictionary::fromString("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); });
    EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
}

TEST(Dictionary, DictListEntriesHaveIndexedPaths) {
    const Dictionary d =
        Dictionary::fromString("jets:\n  - name: jet1\n    theta: 90\n  - name: jet2\n", "m");
    const auto jets = d.dictList("jets");
    ASSERT_EQ(jets.size(), 2u);
    const std::string m = errorOf([&] { jets[1].get<double>("theta"); });
    EXPECT_NE(m.find("jets[1].theta"), std::string::npos) << m;
}

TEST(Dictionary, WholeNumberWithALowerBound) {
    const Dictionary d = Dictionary::fromString("episodes: 0\nenvironments: 3\n", "agentProperties");
    EXPECT_EQ(d.getAtLeastOr<int>("environments", 1, 1), 3);
    EXPECT_EQ(d.getAtLeastOr<long>("missing", 7L, 1L), 7L);
    const std::string m = errorOf([&] { d.getAtLeastOr<long>("episodes", 200L, 1L); });
    EXPECT_NE(m.find("agentProperties:1"), std::string::npos) << m;
    EXPECT_NE(m.find("at least 1, not 0"), std::string::npos) << m;
}

TEST(Dictionary, DuplicateKeyNamesBothLines) {
    const std::string m = errorOf([] { Dictionary::fromString("a: 1\nsub:\n  b: 2\n  b: 3\n", "dup.yaml"); });
    EXPECT_NE(m.find("dup.yaml:4:sub.b"), std::string::npos) << m;
    EXPECT_NE(m.find("at line 3"), std::string::npos) << m;
    EXPECT_THROW(Dictionary::fromString("a: 1\nb: 2\na: 1\n", "dup.yaml"), InputError);
}

TEST(Dictionary, SecondDocumentIsAnError) {
    const std::string m = errorOf([] { Dictionary::fromString("a: 1\n---\na: 2\n", "two.yaml"); });
    EXPECT_NE(m.find("two.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("second YAML document"), std::string::npos) << m;
}

TEST(Dictionary, ListAsKeyNamesFileAndLine) {
    const std::string m = errorOf([] { Dictionary::fromString("a: 1\nb:\n  [1, 2]: 3\n", "key.yaml"); });
    EXPECT_NE(m.find("key.yaml:3:b"), std::string::npos) << m;
    EXPECT_NE(m.find("a list used as a key"), std::string::npos) << m;
    EXPECT_THROW(Dictionary::fromString("? {x: 1}\n: 3\n", "key.yaml"), InputError);
}

TEST(Dictionary, IgnoringAKeyMarksEverythingUnderIt) {
    const Dictionary d =
        Dictionary::fromString("kept: 1\nskipped:\n  a: {b: {c: 1}}\n  d: [{e: 2}]\n", "ignore.yaml");
    EXPECT_EQ(d.get<int>("kept"), 1);
    d.ignore("skipped");
    EXPECT_NO_THROW(d.checkAllRead());
}

TEST(Dictionary, NestingDepthIsBounded) {
    const std::string deep = "a: " + std::string(10000, '[') + std::string(10000, ']') + "\n";
    const std::string m = errorOf([&] { Dictionary::fromString(deep, "deep.yaml"); });
    EXPECT_NE(m.find("deep.yaml:1"), std::string::npos) << m;
    EXPECT_NE(m.find("nested more than 64 deep"), std::string::npos) << m;
}

TEST(Dictionary, AliasExpansionIsBounded) {
    // nine levels of ten aliases each: 10^9 nodes in a few hundred bytes
    std::string text = "ignored:\n  l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 9; ++i) {
        text += fmt::format("  l{}: &l{} [", i, i);
        for (int j = 0; j < 10; ++j)
            text += fmt::format("{}*l{}", j ? ", " : "", i - 1);
        text += "]\n";
    }
    const auto start = std::chrono::steady_clock::now();
    const std::string m = errorOf([&] { Dictionary::fromString(text, "laughs.yaml").ignore("ignored"); });
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    EXPECT_NE(m.find("laughs.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("aliases expand to more than"), std::string::npos) << m;
    EXPECT_THROW(Dictionary::fromString("a: &self [1, *self]\n", "cycle.yaml"), InputError);
    // a few aliases are fine
    const Dictionary d = Dictionary::fromString("a: &v [1, 2]\nb: *v\n", "ok.yaml");
    EXPECT_EQ(d.get<std::vector<int>>("b"), (std::vector<int>{1, 2}));
}
