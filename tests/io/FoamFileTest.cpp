// OpenFOAM ASCII format: tokenizer, dictionary parser, typed readers, error messages and the writer.
#include <gtest/gtest.h>

#include "../ErrorMessage.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <unistd.h>

#include "io/FoamFile.hpp"
#include "io/FoamTokenizer.hpp"
#include "io/FoamWriter.hpp"

using namespace dfdrl;
using dfdrl::test::errorOf;
using namespace dfdrl::foam;

namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

/// A directory removed at the end of the test.
class TempDir {
public:
    explicit TempDir(const std::string& name)
        : dir_(std::filesystem::temp_directory_path() /
               ("dfdrl-foam-" + std::to_string(::getpid()) + "-" + name)) {
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    const std::filesystem::path& dir() const { return dir_; }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path file = dir_ / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file) << text;
        return file;
    }

private:
    std::filesystem::path dir_;
};

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

const char* const velocityFile =
    R"foam(/*--------------------------------*- C++ -*----------------------------------*\
  a field file as OpenFOAM writes it
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       volVectorField;
    location    "0";
    object      U;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

dimensions      [0 1 -1 0 0 0 0];

internalField   nonuniform List<vector> 3((1 0 0) (0.5 -1e-3 0) (2 0 0));

boundaryField
{
    inlet
    {
        type            fixedValue;
        value           uniform (1 0 0);
    }
    outlet
    {
        type            zeroGradient;
    }
    "(top|bottom)"
    {
        type            slip;
    }
    frontAndBack
    {
        type            empty;
    }
}

// ************************************************************************* //
)foam";

} // namespace

// ===================================================================================== tokenizer

TEST(FoamTokenizer, SkipsCommentsAndCountsLines) {
    const auto t = tokenize("a // line comment ; {\n/* block\n comment */ b /**/c\n\n d//x\n", "f");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_TRUE(t[0].isWord("a"));
    EXPECT_EQ(t[0].line, 1);
    EXPECT_TRUE(t[1].isWord("b"));
    EXPECT_EQ(t[1].line, 3);
    EXPECT_TRUE(t[2].isWord("c"));
    EXPECT_EQ(t[2].line, 3);
    EXPECT_TRUE(t[3].isWord("d"));
    EXPECT_EQ(t[3].line, 5);
}

TEST(FoamTokenizer, WordsKeepBalancedParenthesesAndSpecialCharacters) {
    const auto t = tokenize("List<scalar> div(phi,U) $var ${a.b} -inf laplacian(nu,U);wall)", "f");
    ASSERT_EQ(t.size(), 9u);
    EXPECT_TRUE(t[0].isWord("List<scalar>"));
    EXPECT_TRUE(t[1].isWord("div(phi,U)"));
    EXPECT_TRUE(t[2].isWord("$var"));
    EXPECT_TRUE(t[3].isWord("${a.b}"));
    EXPECT_TRUE(t[4].isWord("-inf"));
    EXPECT_TRUE(t[5].isWord("laplacian(nu,U)"));
    EXPECT_TRUE(t[6].isPunct(';'));
    EXPECT_TRUE(t[7].isWord("wall")); // an unbalanced ')' ends the word
    EXPECT_TRUE(t[8].isPunct(')'));
}

TEST(FoamTokenizer, Numbers) {
    const auto t = tokenize("1 -2 +3 0.5 1e-05 .5 -.5e+3 2.0E10 4(", "f");
    ASSERT_EQ(t.size(), 10u);
    for (int i = 0; i < 9; ++i)
        EXPECT_TRUE(t[i].isNumber()) << i << ": " << t[i].text;
    EXPECT_TRUE(t[0].isInteger());
    EXPECT_TRUE(t[1].isInteger());
    EXPECT_TRUE(t[2].isInteger());
    EXPECT_FALSE(t[3].isInteger());
    EXPECT_FALSE(t[4].isInteger());
    EXPECT_EQ(t[6].text, "-.5e+3");
    EXPECT_TRUE(t[8].isInteger());
    EXPECT_TRUE(t[9].isPunct('('));
}

TEST(FoamTokenizer, StringsWithEscapesAndNewlines) {
    const auto t = tokenize("\"a \\\"quoted\\\" // not a comment\" \"two\nlines\" \"/* no */\" x", "f");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_TRUE(t[0].isString());
    EXPECT_EQ(t[0].text, "a \"quoted\" // not a comment");
    EXPECT_EQ(t[1].text, "two\nlines");
    EXPECT_EQ(t[1].line, 1);
    EXPECT_EQ(t[2].text, "/* no */");
    EXPECT_EQ(t[2].line, 2);
    EXPECT_TRUE(t[3].isWord("x"));
    // as in OpenFOAM, only a quote is escaped; other backslashes are kept
    EXPECT_EQ(quote("a\"b\\c"), "\"a\\\"b\\c\"");
    EXPECT_EQ(unescape("a\\\"b\\\\c"), "a\"b\\\\c");
    const auto r = tokenize(R"x("div\(phi\)" "a\\" b)x", "f");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0].text, R"(div\(phi\))");
    EXPECT_EQ(r[1].text, R"(a\\)");
}

TEST(FoamTokenizer, PunctuationAndNestedLists) {
    const auto t = tokenize("((1 2) [0 1] {a;})3{0}", "f");
    std::string kinds;
    for (const Token& k : t)
        kinds += k.isPunct(k.text.empty() ? ' ' : k.text[0]) ? k.text : (k.isNumber() ? "n" : "w");
    EXPECT_EQ(kinds, "((nn)[nn]{w;})n{n}");
}

TEST(FoamTokenizer, DirectivesAreTokens) {
    const auto t = tokenize("#include \"file\" #includeIfPresent x", "f");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_TRUE(t[0].isDirective());
    EXPECT_EQ(t[0].text, "#include");
    EXPECT_TRUE(t[1].isString());
    EXPECT_TRUE(t[2].isDirective());
}

TEST(FoamTokenizer, MalformedTokensNameFileAndLine) {
    EXPECT_TRUE(contains(errorOf([] { tokenize("a\nb 1.2.3", "f.txt"); }), "f.txt:2: bad number '1.2.3'"));
    EXPECT_TRUE(contains(errorOf([] { tokenize("\n\n4abc", "f.txt"); }), "f.txt:3: bad number '4abc'"));
    EXPECT_TRUE(
        contains(errorOf([] { tokenize("a\n\"open\n\n", "f.txt"); }), "f.txt:2: unterminated string"));
    EXPECT_TRUE(contains(errorOf([] { tokenize("a /* open\n\n", "f.txt"); }), "f.txt:1: unterminated /*"));
    EXPECT_TRUE(contains(errorOf([] { tokenize("\ndiv(phi,U", "f.txt"); }), "f.txt:2: unbalanced '('"));
    EXPECT_TRUE(contains(errorOf([] { tokenize("code #{ x #}", "f.txt"); }), "f.txt:1: verbatim"));
}

// ===================================================================================== dictionaries

TEST(FoamDict, ReadsAFieldFile) {
    const Dict U = Dict::parse(velocityFile, "case/0/U");
    ASSERT_TRUE(U.header());
    EXPECT_EQ(U.header()->className, "volVectorField");
    EXPECT_EQ(U.header()->object, "U");
    EXPECT_EQ(U.header()->location, "0");
    EXPECT_EQ(U.header()->format, "ascii");
    EXPECT_EQ(U.header()->line, 4);
    EXPECT_EQ(U.keys(), (std::vector<std::string>{"dimensions", "internalField", "boundaryField"}));

    const Dimensions d = U.dimensions("dimensions");
    EXPECT_EQ(d, (Dimensions{0, 1, -1, 0, 0, 0, 0}));
    const std::vector<Vector> cells = U.vectorField("internalField", 3);
    ASSERT_EQ(cells.size(), 3u);
    EXPECT_EQ(cells[1], Vector(0.5, -1e-3, 0));

    const Dict bf = U.subDict("boundaryField");
    EXPECT_EQ(bf.keys(), (std::vector<std::string>{"inlet", "outlet", "(top|bottom)", "frontAndBack"}));
    EXPECT_TRUE(bf.isDict("inlet"));
    EXPECT_FALSE(U.isDict("dimensions"));
    const Dict inlet = bf.subDict("inlet");
    EXPECT_EQ(inlet.word("type"), "fixedValue");
    const std::vector<Vector> v = inlet.vectorField("value", 4);
    EXPECT_EQ(v, std::vector<Vector>(4, Vector(1, 0, 0)));
    EXPECT_EQ(bf.subDict("outlet").word("type"), "zeroGradient");
    EXPECT_EQ(bf.subDict("frontAndBack").word("type"), "empty");
    // a quoted keyword is a regular expression
    EXPECT_TRUE(bf.isPattern("(top|bottom)"));
    EXPECT_TRUE(bf.has("top"));
    EXPECT_EQ(bf.subDict("bottom").word("type"), "slip");
    EXPECT_FALSE(bf.has("left"));
    EXPECT_NO_THROW(U.checkAllRead());
}

TEST(FoamDict, LocationsGiveFileLineAndKeyPath) {
    const Dict U = Dict::parse(velocityFile, "case/0/U");
    const Dict inlet = U.subDict("boundaryField").subDict("inlet");
    EXPECT_EQ(inlet.location("value").str(), "case/0/U:23:boundaryField.inlet.value");
    EXPECT_EQ(inlet.location().str(), "case/0/U:21:boundaryField.inlet");
    // a missing key: the dictionary's position
    EXPECT_EQ(inlet.location("gradient").str(), "case/0/U:21:boundaryField.inlet.gradient");
    const std::string m = errorOf([&] { inlet.scalar("gradient"); });
    EXPECT_TRUE(contains(m, "case/0/U:21:boundaryField.inlet.gradient: required entry 'gradient' is missing"))
        << m;
    // a wrong type: the value's line
    const std::string w = errorOf([&] { inlet.scalar("type"); });
    EXPECT_TRUE(
        contains(w, "case/0/U:22:boundaryField.inlet.type: expected a number, found word 'fixedValue'"))
        << w;
}

TEST(FoamDict, TypedValues) {
    const Dict d = Dict::parse(R"(
        n       42;
        big     2147483648;
        x       -1.5e-3;
        name    "quoted name";
        w       linear;
        on      yes;
        off     off;
        v       (1 2.5 -3);
        list    5(1 2 3 4 5);
        labels  List<label> 3{7};
        words   2(wall patch);
        noSize  (0.5 1.5);
        vectors ((0 0 0) (1 1 1));
        empty   ;
        scheme  Gauss linear corrected;
        nan     nan;
    )",
                               "d");
    EXPECT_EQ(d.label("n"), 42);
    EXPECT_TRUE(contains(errorOf([&] { d.label("big"); }), "out of the range of a label"));
    EXPECT_TRUE(contains(errorOf([&] { d.label("x"); }), "expected an integer, found number '-1.5e-3'"));
    EXPECT_EQ(d.scalar("x"), -1.5e-3);
    EXPECT_EQ(d.scalar("n"), 42.0);
    EXPECT_EQ(d.text("name"), "quoted name");
    EXPECT_TRUE(contains(errorOf([&] { d.word("name"); }), "expected a word, found string"));
    EXPECT_EQ(d.word("w"), "linear");
    EXPECT_EQ(d.text("w"), "linear");
    EXPECT_TRUE(d.boolean("on"));
    EXPECT_FALSE(d.boolean("off"));
    EXPECT_TRUE(contains(errorOf([&] { d.boolean("w"); }), "'linear' is not a switch"));
    EXPECT_EQ(d.vector("v"), Vector(1, 2.5, -3));
    EXPECT_EQ(d.scalarList("list"), (std::vector<Scalar>{1, 2, 3, 4, 5}));
    EXPECT_EQ(d.labelList("labels"), (std::vector<Label>{7, 7, 7}));
    EXPECT_EQ(d.wordList("words"), (std::vector<std::string>{"wall", "patch"}));
    EXPECT_EQ(d.scalarList("noSize"), (std::vector<Scalar>{0.5, 1.5}));
    EXPECT_EQ(d.vectorList("vectors").size(), 2u);
    EXPECT_TRUE(d.tokens("empty").empty());
    const std::vector<Token> t = d.tokens("scheme");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_TRUE(t[2].isWord("corrected"));
    EXPECT_TRUE(std::isnan(d.scalar("nan")));
    EXPECT_EQ(d.labelOr("missing", 3), 3);
    EXPECT_EQ(d.scalarOr("x", 0.0), -1.5e-3);
    EXPECT_EQ(d.wordOr("missing", "dflt"), "dflt");
    // trailing tokens are an error
    EXPECT_TRUE(contains(errorOf([&] { d.word("scheme"); }), "unexpected word 'linear' after the value"));
}

TEST(FoamDict, FieldValues) {
    const Dict d = Dict::parse(R"(
        u       uniform 2.5;
        n       nonuniform List<scalar> 4(1 2 3 4);
        long    nonuniform List<scalar>
4
(
1
2
3
4
)
;
        c       nonuniform List<scalar> 3{0.25};
        e       nonuniform List<scalar> 0();
        v       uniform (1 2 3);
        nv      nonuniform List<vector> 2((1 2 3) (4 5 6));
        wrong   nonuniform List<vector> 2((1 2 3) (4 5 6));
        bare    1.0;
    )",
                               "case/0/p");
    EXPECT_EQ(d.scalarField("u", 3), (std::vector<Scalar>{2.5, 2.5, 2.5}));
    EXPECT_EQ(d.scalarField("n", 4), (std::vector<Scalar>{1, 2, 3, 4}));
    EXPECT_EQ(d.scalarField("long", 4), (std::vector<Scalar>{1, 2, 3, 4}));
    EXPECT_EQ(d.scalarField("c", 3), (std::vector<Scalar>{0.25, 0.25, 0.25}));
    EXPECT_TRUE(d.scalarField("e", 0).empty());
    EXPECT_EQ(d.vectorField("v", 2), std::vector<Vector>(2, Vector(1, 2, 3)));
    EXPECT_EQ(d.vectorField("nv", 2)[1], Vector(4, 5, 6));

    const std::string size = errorOf([&] { d.scalarField("long", 5); });
    EXPECT_TRUE(contains(size, "case/0/p:4:long: the field has 4 values, but 5 are expected")) << size;
    const std::string type = errorOf([&] { d.scalarField("wrong", 2); });
    EXPECT_TRUE(contains(type, "expected List<scalar> after 'nonuniform', found 'List<vector>'")) << type;
    const std::string bare = errorOf([&] { d.scalarField("bare", 2); });
    EXPECT_TRUE(contains(bare, "case/0/p:18:bare: expected 'uniform' or 'nonuniform', found number '1.0'"))
        << bare;
}

TEST(FoamDict, ListSizeMismatchNamesTheLine) {
    const Dict d = Dict::parse("a 1;\nlist 3\n(\n1\n2\n);\n", "f");
    const std::string m = errorOf([&] { d.scalarList("list"); });
    EXPECT_TRUE(contains(m, "f:2:list: the list size is given as 3, but the list has 2 entries")) << m;
}

TEST(FoamDict, BadNumberInAFieldNamesTheLine) {
    const std::string m = errorOf(
        [] { Dict::parse("internalField nonuniform List<scalar> 3\n(\n1\n2.5.1\n3\n);\n", "case/0/p"); });
    EXPECT_TRUE(contains(m, "case/0/p:4: bad number '2.5.1'")) << m;
}

TEST(FoamDict, MalformedDictionariesNameFileAndLine) {
    const auto err = [](const std::string& text) { return errorOf([&] { Dict::parse(text, "sys/d"); }); };
    // unclosed brace: the line of the '{' that is not closed
    EXPECT_TRUE(contains(err("a 1;\nouter\n{\n    inner { b 2; }\n    c 3;\n"),
                         "sys/d:3: '{' opened here for 'outer' is not closed"));
    EXPECT_TRUE(contains(err("a 1;\nb 2\n"), "sys/d:2: entry 'b' is not terminated by ';'"));
    EXPECT_TRUE(contains(err("d\n{\n  a 1\n}\n"), "sys/d:4: missing ';' after the value of 'a' (line 3)"));
    EXPECT_TRUE(contains(err("a (1 2;\n"), "sys/d:1: '(' opened here in entry 'a' is not closed"));
    EXPECT_TRUE(contains(err("a (1 2]);\n"), "sys/d:1: ']' does not match the '(' opened at line 1"));
    EXPECT_TRUE(contains(err("a 1;\n}\n"), "sys/d:2: expected a keyword, found '}'"));
    EXPECT_TRUE(contains(err("a 1;\n\n24 (1 2);\n"), "sys/d:3: expected a keyword, found number '24'"));
    EXPECT_TRUE(
        contains(err("a 1;\nb 2;\na 3;\n"), "sys/d:3:a: duplicate entry 'a' (first defined at line 1)"));
    EXPECT_TRUE(
        contains(err("a 1;\n#inputMode merge\n"), "sys/d:2: directive '#inputMode' is not supported"));
    EXPECT_TRUE(contains(err("a #calc \"1+2\";\n"), "sys/d:1: directive '#calc' inside the value of 'a'"));
    EXPECT_TRUE(contains(err("\"(unclosed\" 1;\n"), "sys/d:1: invalid regular expression"));
}

TEST(FoamDict, RejectsBinaryFormat) {
    const std::string m = errorOf([] {
        Dict::parse("FoamFile\n{\n    version 2.0;\n    format binary;\n    class volScalarField;\n}\n",
                    "0/p");
    });
    EXPECT_TRUE(contains(m, "0/p:4:FoamFile.format: binary files are not supported")) << m;
    EXPECT_TRUE(contains(m, "foamFormatConvert")) << m;
    EXPECT_TRUE(
        contains(errorOf([] { Dict::parse("FoamFile { format xml; }", "0/p"); }), "unknown format 'xml'"));
}

TEST(FoamDict, CheckAllReadCatchesATypo) {
    const Dict U = Dict::parse(R"(dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet
    {
        type fixedValue;
        valeu uniform (1 0 0);
    }
}
)",
                               "case/0/U");
    U.dimensions("dimensions");
    U.vectorField("internalField", 10);
    const Dict inlet = U.subDict("boundaryField").subDict("inlet");
    EXPECT_EQ(inlet.word("type"), "fixedValue");
    EXPECT_FALSE(inlet.has("value")); // the boundary condition looks for `value`, finds none ...
    const std::string m = errorOf([&] { U.checkAllRead(); });
    // ... and the unread `valeu` is reported where it is, with a suggestion
    EXPECT_TRUE(contains(m, "case/0/U:8:boundaryField.inlet.valeu: unknown entry 'valeu'")) << m;
    EXPECT_TRUE(contains(m, "did you mean 'value'?")) << m;
    // the message for a missing key also points to the likely typo
    const std::string missing = errorOf([&] { inlet.vectorField("value", 3); });
    EXPECT_TRUE(contains(missing, "(there is 'valeu': a typo?)")) << missing;
    inlet.ignore("valeu");
    EXPECT_NO_THROW(U.checkAllRead());
}

TEST(FoamDict, CheckAllReadAndPatterns) {
    const Dict d = Dict::parse("\".*\" { type zeroGradient; }\n\"(a|b)\" { type fixedValue; valeu 1; }\n"
                               "c { type slip; }\n",
                               "0/p");
    EXPECT_EQ(d.subDict("c").word("type"), "slip");
    EXPECT_NO_THROW(d.checkAllRead()); // unmatched patterns are defaults, not typos
    EXPECT_EQ(d.subDict("a").word("type"), "fixedValue");
    const std::string m = errorOf([&] { d.checkAllRead(); }); // but inside a matched one they are
    EXPECT_TRUE(contains(m, "0/p:2:(a|b).valeu: unknown entry 'valeu'")) << m;
}

TEST(FoamDict, CheckAllReadReportsUnreadSubDictionariesAndCounts) {
    const Dict d = Dict::parse("a 1;\nsub { x 1; y 2; }\nother { z 3; }\nb 2;\n", "f");
    d.label("a");
    d.subDict("sub").label("x");
    const std::string m = errorOf([&] { d.checkAllRead(); });
    EXPECT_TRUE(contains(m, "f:2:sub.y: unknown entry 'y'")) << m;
    EXPECT_TRUE(contains(m, "2 more unused: other, b")) << m;
}

TEST(FoamDict, IncludesRelativeToTheFile) {
    const TempDir tmp("include");
    tmp.write("case/0/include/initialConditions", "pressure 1e5;\nflowVelocity (10 0 0);\n");
    const auto file = tmp.write("case/0/U", "#include \"include/initialConditions\"\n"
                                            "#includeIfPresent \"notThere\"\n"
                                            "internalField uniform (1 0 0);\n"
                                            "pressure 2e5; // replaces the included value\n");
    const Dict d = Dict::readFile(file);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"pressure", "flowVelocity", "internalField"}));
    EXPECT_EQ(d.scalar("pressure"), 2e5);
    EXPECT_EQ(d.vector("flowVelocity"), Vector(10, 0, 0));
    EXPECT_TRUE(contains(d.location("flowVelocity").str(), "initialConditions:2:flowVelocity"));
    EXPECT_EQ(d.location("pressure").line, 4);

    const auto missing = tmp.write("case/0/p", "a 1;\n#include \"nowhere\"\n");
    EXPECT_TRUE(contains(errorOf([&] { Dict::readFile(missing); }), "0/p:2: #include: file"));
    const auto cycle = tmp.write("case/0/cycle", "#include \"cycle\"\n");
    EXPECT_TRUE(contains(errorOf([&] { Dict::readFile(cycle); }), "an #include cycle?"));
}

TEST(FoamDict, IncludeNeverEchoesTheIncludedText) {
    const TempDir tmp("includeForeign");
    tmp.write("secret", "root:x:0:0:root:/root:/bin/bash\n");
    const auto relative = tmp.write("case/0/U", "a 1;\n#include \"../../secret\"\n");
    const std::string m = errorOf([&] { Dict::readFile(relative); });
    EXPECT_TRUE(contains(m, "0/U:2: #include \"../../secret\": the included file is not a valid dictionary"))
        << m;
    EXPECT_FALSE(contains(m, "root:x")) << m;

    const auto absolute = tmp.write("case/0/p", "a 1;\n#include \"/etc/passwd\"\n");
    const std::string a = errorOf([&] { Dict::readFile(absolute); });
    EXPECT_TRUE(contains(a, "0/p:2: #include \"/etc/passwd\": absolute paths are not allowed")) << a;
}

TEST(FoamDict, NestingDepthIsBounded) {
    std::string braces;
    for (int i = 0; i < 10000; ++i)
        braces += "a {\n";
    const std::string m = errorOf([&] { Dict::parse(braces, "0/U"); });
    EXPECT_TRUE(contains(m, "0/U:65: dictionaries nested more than 64 deep")) << m;
    const std::string brackets = "internalField " + std::string(10000, '(') + std::string(10000, ')') + ";\n";
    const std::string b = errorOf([&] { Dict::parse(brackets, "0/p"); });
    EXPECT_TRUE(contains(b, "0/p:1: brackets nested more than 64 deep")) << b;
}

TEST(FoamDict, ListSizesAreCheckedBeforeAllocating) {
    const Dict d = Dict::parse("points 2000000000 ((0 0 0) (1 0 0));\nlabels 1000000000{7};\n"
                               "faces 2000000000(3(0 1 2));\n",
                               "constant/polyMesh/points");
    const std::string m = errorOf([&] { d.vectorList("points"); });
    EXPECT_TRUE(contains(m, "points:1:points: the list size 2000000000 is more than the rest of the file"))
        << m;
    const std::string u = errorOf([&] { d.labelList("labels"); });
    EXPECT_TRUE(contains(u, "points:2:labels: the uniform list size 1000000000 is more than")) << u;
    const std::string f = errorOf([&] { d.reader("faces").readLabelListList(); });
    EXPECT_TRUE(contains(f, "points:3:faces: the list size 2000000000 is more than")) << f;
}

TEST(FoamDict, MissingAndCompressedFiles) {
    const TempDir tmp("gz");
    const std::string none = errorOf<IOError>([&] { Dict::readFile(tmp.dir() / "nothing"); });
    EXPECT_TRUE(contains(none, "nothing: no such file")) << none;
    tmp.write("points.gz", "not really gzip");
    const std::string gz = errorOf<IOError>([&] { readListFile(tmp.dir() / "points"); });
    EXPECT_TRUE(contains(gz, "points.gz exists: compressed files are not supported")) << gz;
    EXPECT_TRUE(contains(gz, "gunzip")) << gz;
}

TEST(FoamDict, ListFilesAndDictLists) {
    const TempDir tmp("list");
    const auto file = tmp.write("boundary", R"(FoamFile { version 2.0; format ascii; class polyBoundaryMesh;
    object boundary; }
2
(
    walls
    {
        type            wall;
        inGroups        List<word> 1(wall);
        nFaces          10;
        startFace       7;
    }
    frontAndBack { type empty; nFaces 12; startFace 17; }
)
)");
    ListFile f = readListFile(file);
    ASSERT_TRUE(f.header);
    EXPECT_EQ(f.header->className, "polyBoundaryMesh");
    const Dict patches = f.body.readDictList();
    f.body.expectEnd();
    EXPECT_EQ(patches.keys(), (std::vector<std::string>{"walls", "frontAndBack"}));
    EXPECT_EQ(patches.subDict("walls").wordList("inGroups"), (std::vector<std::string>{"wall"}));
    EXPECT_EQ(patches.subDict("frontAndBack").label("startFace"), 17);
    EXPECT_EQ(patches.subDict("walls").location("nFaces").str(), file.string() + ":9:walls.nFaces");

    const auto faces = tmp.write("faces", "3\n(\n4(0 1 2 3)\n3(1 2 3)\n(4 5 6 7 8)\n)\n");
    ListFile ff = readListFile(faces);
    EXPECT_FALSE(ff.header);
    const CompactLabelLists l = ff.body.readLabelListList({0, 8, "vertex"}, 3);
    EXPECT_EQ(l.offsets, (std::vector<Label>{0, 4, 7, 12}));
    EXPECT_EQ(l.values.size(), 12u);

    const auto bad = tmp.write("badFaces", "2\n(\n4(0 1 2 3)\n3(1 2 9)\n)\n");
    ListFile bf = readListFile(bad);
    const std::string m = errorOf([&] { bf.body.readLabelListList({0, 8, "vertex"}, 3); });
    EXPECT_TRUE(contains(m, "badFaces:4: entry 1: vertex 9 is outside the valid range [0, 8]")) << m;
    const auto small = tmp.write("smallFaces", "2\n(\n4(0 1 2 3)\n2(1 2)\n)\n");
    ListFile sf = readListFile(small);
    const std::string s = errorOf([&] { sf.body.readLabelListList({0, 8, "vertex"}, 3); });
    EXPECT_TRUE(contains(s, "smallFaces:4: entry 1 has 2 values; at least 3 are needed")) << s;
}

TEST(FoamDict, ParsesABlockMeshDict) {
    const Dict d =
        Dict::readFile(std::filesystem::path(DFDRL_SOURCE_DIR) / "tests/data/foam/blockMeshDict.graded");
    EXPECT_EQ(d.header()->object, "blockMeshDict");
    EXPECT_EQ(d.scalar("scale"), 0.1);
    const std::vector<Vector> vertices = d.vectorList("vertices");
    ASSERT_EQ(vertices.size(), 12u);
    EXPECT_EQ(vertices[11], Vector(3, 1, 0.5));
    const std::vector<Token> blocks = d.tokens("blocks");
    ASSERT_EQ(blocks.size(), 2u * (1 + 10 + 5 + 1 + 5) + 2);
    EXPECT_TRUE(blocks[1].isWord("hex"));
    EXPECT_TRUE(d.tokens("edges").size() == 2u);
    // the boundary is a list of named dictionaries
    const Dict boundary = d.reader("boundary").readDictList();
    EXPECT_EQ(boundary.keys(), (std::vector<std::string>{"inlet", "outlet", "walls", "sides"}));
    EXPECT_EQ(boundary.subDict("walls").word("type"), "wall");
    EXPECT_EQ(boundary.subDict("sides").location("faces").str(), d.file() + ":67:boundary.sides.faces");
}

// ===================================================================================== writer

TEST(FoamWriter, WritesOpenFoamLayout) {
    Writer w;
    Header h;
    h.className = "volScalarField";
    h.location = "0";
    h.object = "p";
    w.header(h);
    w.dimensions("dimensions", {0, 2, -2, 0, 0, 0, 0});
    w.uniformField("internalField", 0.0);
    w.beginDict("boundaryField");
    w.beginDict("inlet");
    w.word("type", "zeroGradient");
    w.endDict();
    w.endDict();
    w.footer();
    const std::string& s = w.str();
    EXPECT_TRUE(contains(s,
                         "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                         "    class       volScalarField;\n    location    \"0\";\n    object      p;\n}\n"))
        << s;
    EXPECT_TRUE(contains(s, "\ndimensions      [0 2 -2 0 0 0 0];\n")) << s;
    EXPECT_TRUE(contains(s, "\ninternalField   uniform 0;\n")) << s;
    EXPECT_TRUE(
        contains(s, "boundaryField\n{\n    inlet\n    {\n        type            zeroGradient;\n    }\n}\n"))
        << s;
    EXPECT_TRUE(
        contains(s, "// ************************************************************************* //\n"));
}

TEST(FoamWriter, FieldsRoundTripBitExactly) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<Scalar> s(1000);
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = uniform(rng) * std::pow(10.0, static_cast<int>(i % 40) - 20);
    s[0] = 0.1;
    s[1] = -0.0;
    s[2] = std::numeric_limits<double>::denorm_min();
    s[3] = std::numeric_limits<double>::max();
    s[4] = 1.0 / 3.0;
    s[5] = std::numeric_limits<double>::epsilon();
    s[6] = 1e21;
    s[7] = 123456789012345678.0;
    std::vector<Vector> v(500);
    for (Vector& x : v)
        x = Vector(uniform(rng), uniform(rng) * 1e-8, uniform(rng) * 1e8);
    const std::vector<Vector> shortList(v.begin(), v.begin() + 3);

    Writer w;
    Header h;
    h.className = "volScalarField";
    h.object = "p";
    w.header(h);
    w.field("internalField", s);
    w.field("short", std::span<const Scalar>(s.data(), 5));
    w.field("vectors", v);
    w.field("shortVectors", shortList);
    w.field("uniformVectors", std::vector<Vector>(7, Vector(0.1, 0.2, 0.3)));
    w.scalar("pi", M_PI);
    w.vector("e", Vector(std::exp(1.0), -std::exp(-1.0), 0));
    w.footer();

    const Dict d = Dict::parse(w.str(), "written");
    const std::vector<Scalar> s2 = d.scalarField("internalField", 1000);
    for (std::size_t i = 0; i < s.size(); ++i)
        ASSERT_TRUE(sameBits(s[i], s2[i])) << i << ": " << s[i] << " read as " << s2[i];
    EXPECT_EQ(d.scalarField("short", 5), std::vector<Scalar>(s.begin(), s.begin() + 5));
    const std::vector<Vector> v2 = d.vectorField("vectors", 500);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(sameBits(v[i][k], v2[i][k])) << i;
    EXPECT_EQ(d.vectorField("shortVectors", 3), shortList);
    EXPECT_TRUE(contains(w.str(), "uniformVectors  uniform (0.1 0.2 0.3);"));
    EXPECT_EQ(d.vectorField("uniformVectors", 7), std::vector<Vector>(7, Vector(0.1, 0.2, 0.3)));
    EXPECT_EQ(d.scalar("pi"), M_PI);
    EXPECT_EQ(d.vector("e"), Vector(std::exp(1.0), -std::exp(-1.0), 0));
    EXPECT_NO_THROW(d.checkAllRead());
}

TEST(FoamWriter, NonFiniteValuesRoundTrip) {
    Writer w;
    const std::vector<Scalar> s{1.0, std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), std::nan("")};
    w.nonuniformField("f", s);
    const std::vector<Scalar> r = Dict::parse(w.str(), "w").scalarField("f", 4);
    EXPECT_EQ(r[1], s[1]);
    EXPECT_EQ(r[2], s[2]);
    EXPECT_TRUE(std::isnan(r[3]));
}

TEST(FoamWriter, PrecisionLikeWritePrecision) {
    Writer w(6);
    w.scalar("pi", M_PI);
    w.uniformField("u", 1.0 / 3.0);
    EXPECT_EQ(w.str(), "pi              3.14159;\nu               uniform 0.333333;\n");
    EXPECT_EQ(Writer().formatScalar(0.1), "0.1");
    EXPECT_EQ(Writer().formatScalar(1e-5), "1e-05");
    EXPECT_THROW(Writer(-1), Error);
}

TEST(FoamWriter, ParsedDictionaryRewritesToTheSameDictionary) {
    const char* const text = R"foam(
    ddtSchemes { default Euler; }
    divSchemes
    {
        default         none;
        div(phi,U)      Gauss linearUpwind grad(U);
        "div\(.*\)"     Gauss linear;
    }
    vertices ((0 0 0) (1 0 0));
    blocks ( hex (0 1 2 3 4 5 6 7) (3 2 1) simpleGrading (2 1 1) );
    boundary ( walls { type wall; faces ((0 1 2 3)); } );
    compact 3{0.5};
    name "a \"b\"";
)foam";
    const Dict d = Dict::parse(text, "fvSchemes");
    Writer w;
    w.dict(d);
    const Dict again = Dict::parse(w.str(), "rewritten");
    EXPECT_EQ(again.keys(), d.keys());
    EXPECT_TRUE(again.subDict("divSchemes").isPattern("div\\(.*\\)"));
    const auto sameTokens = [](const std::vector<Token>& a, const std::vector<Token>& b) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].type != b[i].type || a[i].text != b[i].text)
                return false;
        return true;
    };
    for (const char* key : {"vertices", "blocks", "boundary", "compact", "name"})
        EXPECT_TRUE(sameTokens(d.tokens(key), again.tokens(key))) << key << "\n" << w.str();
    EXPECT_EQ(again.subDict("divSchemes").tokens("div(phi,U)").size(), 3u);
    EXPECT_EQ(again.text("name"), "a \"b\"");
    EXPECT_TRUE(contains(w.str(), "blocks          (hex (0 1 2 3 4 5 6 7) (3 2 1) simpleGrading (2 1 1));"))
        << w.str();
    EXPECT_TRUE(contains(w.str(), "compact         3{0.5};")) << w.str();
}

TEST(FoamWriter, ListFilesRoundTrip) {
    const TempDir tmp("lists");
    const std::vector<Label> labels{0, 0, 1, 5, 2147483647};
    const std::vector<Label> offsets{0, 4, 7};
    const std::vector<Label> verts{0, 1, 2, 3, 3, 2, 4};
    {
        Writer w;
        Header h;
        h.className = "labelList";
        h.object = "owner";
        h.note = "nCells:6";
        w.header(h);
        w.list(labels);
        w.footer();
        w.writeFile(tmp.dir() / "sub/owner");
        Writer f;
        f.faceList(offsets, verts);
        f.writeFile(tmp.dir() / "faces");
    }
    ListFile owner = readListFile(tmp.dir() / "sub/owner");
    EXPECT_EQ(owner.header->note, "nCells:6");
    EXPECT_EQ(owner.body.readLabelList(), labels);
    owner.body.expectEnd();
    ListFile faces = readListFile(tmp.dir() / "faces");
    const CompactLabelLists l = faces.body.readLabelListList();
    EXPECT_EQ(l.offsets, offsets);
    EXPECT_EQ(l.values, verts);
    // no temporary file is left behind
    for (const auto& e : std::filesystem::recursive_directory_iterator(tmp.dir()))
        EXPECT_FALSE(contains(e.path().filename().string(), ".tmp")) << e.path();
}
