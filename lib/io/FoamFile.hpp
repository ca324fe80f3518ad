#pragma once
// Reading OpenFOAM's ASCII file format: dictionaries (system/*, 0/U, 0/p, blockMeshDict) and list files
// (constant/polyMesh/points, faces, owner, neighbour, boundary).
//
//   const foam::Dict U = foam::Dict::readFile(caseDir / "0/U");
//   const foam::Dimensions dims = U.dimensions("dimensions");
//   const std::vector<Vector> cells = U.vectorField("internalField", mesh.nCells());
//   const foam::Dict inlet = U.subDict("boundaryField").subDict("inlet");
//   const std::string type = inlet.word("type");
//   ...
//   U.checkAllRead(); // a key nobody read (a typo such as `valeu`) is an InputError: "did you mean 'value'?"
//
//   foam::ListFile points = foam::readListFile(polyMeshDir / "points");
//   const std::vector<Vector> p = points.body.readVectorList();
//   points.body.expectEnd();
//
// Format: OpenFOAM user guide, section 2.2 "Basic input/output file format".
// - An optional header `FoamFile { version 2.0; format ascii; class ...; location "..."; object ...; }`,
//   then entries `keyword value;` or `keyword { entries }`.
// - A quoted keyword with regex characters ("(inlet|outlet)") is a pattern, matched when no literal
//   keyword matches, the last one first.
// - Directives: `#include "file"` (relative to the including file), `#includeIfPresent`, `#sinclude`.
//   Any other (#inputMode, #calc, #codeStream, #{ #}, ...) is an InputError.
// - `$variable` is kept as a word, not expanded.
// - A keyword repeated in one file is an InputError; an entry from a later #include, or after one,
//   replaces the earlier entry, as in OpenFOAM.
// - Binary files (`format binary`) and compressed files (`.gz`) are rejected with an explanation.
//
// Every error names file:line:key (key path such as boundaryField.inlet.value).  Reading numbers
// allocates nothing (std::from_chars on views of the text), so a 160k-face list reads in milliseconds.
#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "io/FoamTokenizer.hpp"

namespace dfdrl::foam {

/// Exponents of [mass length time temperature moles current luminous-intensity].
using Dimensions = std::array<Scalar, 7>;

/// The FoamFile header.
struct Header {
    std::string version = "2.0";
    std::string format = "ascii";
    std::string className{}; // `class`: dictionary, volScalarField, vectorField, faceList, polyBoundaryMesh
    std::string location{};  // e.g. "constant/polyMesh" or "0"
    std::string object{};    // the file's name
    std::string note{};      // polyMesh owner/neighbour: "nPoints:.. nCells:.. nFaces:.. nInternalFaces:.."
    int line = 0;            // line of the `FoamFile` keyword
};

/// A list of label lists in compressed form: list i is values[offsets[i] .. offsets[i+1]).
struct CompactLabelLists {
    std::vector<Label> offsets{0};
    std::vector<Label> values;

    Label size() const { return static_cast<Label>(offsets.size()) - 1; }
};

/// Allowed values of the labels of a list; `what` names them in the error ("owner cell", "vertex").
struct LabelRange {
    Label min = std::numeric_limits<Label>::min();
    Label max = std::numeric_limits<Label>::max(); // inclusive
    std::string_view what = "value";
};

class Dict;
namespace detail {
struct DictData;
struct Entry;
} // namespace detail

/// The largest size of a uniform list `n{x}` (its entries are not in the text to bound it).
constexpr Label maxUniformListSize = 100'000'000;

/// Reads the tokens of one entry's value (or of a list file's body) with typed, checked readers.
/// Errors name the file, the line of the offending token and the entry's key.
class TokenReader {
public:
    TokenReader(std::shared_ptr<const Source> source, std::size_t begin, std::size_t end, int line,
                std::string key);

    bool atEnd();
    TokenView next();
    TokenView peek();

    std::string readWord();
    std::string readText(); // a word or a quoted string
    Scalar readScalar();    // numbers, and the words nan, inf, -inf (as written for non-finite values)
    Label readLabel();
    Vector readVector(); // (x y z)
    void expectPunct(char c);
    /// Lists: `N ( a b ... )`, `( a b ... )` or the uniform compact form `N{a}`.
    std::vector<Scalar> readScalarList();
    std::vector<Label> readLabelList(const LabelRange& range = {});
    std::vector<Vector> readVectorList();
    std::vector<std::string> readWordList(); // accepts a leading `List<word>`
    /// A list of label lists, e.g. polyMesh faces `N ( 4(0 1 2 3) ... )`; every sublist needs at least
    /// `minSize` entries in `range`.
    CompactLabelLists readLabelListList(const LabelRange& range = {}, Label minSize = 0);
    /// A list of named dictionaries, e.g. polyMesh boundary `N ( inlet { ... } outlet { ... } )`, as one
    /// Dict whose keys are the names in order.
    Dict readDictList();
    /// Throws unless all tokens were read.
    void expectEnd();

    /// The location of the token read last (or of the value's start).
    SourceLocation location() const;
    InputError error(const std::string& message) const;
    InputError errorAt(int line, const std::string& message) const;
    const std::string& key() const { return key_; }
    const std::shared_ptr<const Source>& source() const { return source_; }

private:
    TokenView expectToken(const char* what);
    /// A declared list size n: at most maxUniformListSize for `n{x}`, else no more entries than the
    /// rest of the text could hold at `minChars` characters each.
    void checkListSize(Label n, bool uniform, std::size_t minChars) const;
    template <class T, class ReadElement>
    std::vector<T> readList(const char* what, std::size_t minChars, ReadElement&& readElement);

    std::shared_ptr<const Source> source_;
    Lexer lexer_;
    std::string key_;
    int lastLine_;
};

/// A parsed dictionary: ordered entries, each a sub-dictionary or a list of tokens, with its line.
/// Copies and sub-dictionaries share the record of which keys were read (for checkAllRead()).
class Dict {
public:
    /// Reads a dictionary file (header optional). Throws IOError if it cannot be read, InputError if
    /// malformed or binary.
    static Dict readFile(const std::filesystem::path& file);
    /// Parses `text`; `fileName` is used in messages and to resolve #include.
    static Dict parse(std::string text, const std::string& fileName);

    /// The FoamFile header (top-level dictionary of a file that has one).
    const std::optional<Header>& header() const;
    const std::string& file() const;
    const std::string& path() const; // key path of this dictionary, e.g. "boundaryField.inlet"

    bool has(std::string_view key) const;
    bool isDict(std::string_view key) const;
    std::vector<std::string> keys() const; // in file order (patterns as written, without quotes)
    /// Whether the entry `key` was written as a quoted regular expression.
    bool isPattern(std::string_view key) const;

    Dict subDict(std::string_view key) const;
    std::optional<Dict> optionalSubDict(std::string_view key) const;
    std::vector<Token> tokens(std::string_view key) const;
    /// A reader over the value of `key` for formats the typed readers below do not cover.
    TokenReader reader(std::string_view key) const;

    std::string word(std::string_view key) const;
    std::string wordOr(std::string_view key, const std::string& fallback) const;
    std::string text(std::string_view key) const; // a word or a quoted string
    Scalar scalar(std::string_view key) const;
    Scalar scalarOr(std::string_view key, Scalar fallback) const;
    Label label(std::string_view key) const;
    Label labelOr(std::string_view key, Label fallback) const;
    Vector vector(std::string_view key) const;
    /// As scalar(), scalarOr() and vector(), for parameters: nan and inf are InputErrors.
    Scalar finiteScalar(std::string_view key) const;
    Scalar finiteScalarOr(std::string_view key, Scalar fallback) const;
    Vector finiteVector(std::string_view key) const;
    bool boolean(std::string_view key) const; // true/false, on/off, yes/no, y/n
    bool booleanOr(std::string_view key, bool fallback) const;
    /// `[0 1 -1 0 0 0 0]` (7 or 5 exponents).
    Dimensions dimensions(std::string_view key) const;
    std::vector<Scalar> scalarList(std::string_view key) const;
    std::vector<Label> labelList(std::string_view key) const;
    std::vector<Vector> vectorList(std::string_view key) const;
    std::vector<std::string> wordList(std::string_view key) const;
    /// A field value of n entries: `uniform X`, or `nonuniform List<scalar> N ( ... )` (also `N{X}`).
    /// A size other than n is an InputError giving both.
    std::vector<Scalar> scalarField(std::string_view key, Label n) const;
    std::vector<Vector> vectorField(std::string_view key, Label n) const;

    /// Location of the entry `key` (its line and key path); for a missing key, of this dictionary.
    SourceLocation location(std::string_view key) const;
    SourceLocation location() const;
    InputError error(std::string_view key, const std::string& message) const;

    /// Throws an InputError for the first entry (recursively) that no one read, suggesting the closest
    /// key that was asked for.  Pattern entries that matched no lookup are not reported (a default such as
    /// ".*" { type zeroGradient; } need not be used), but the entries inside a matched one are checked.
    void checkAllRead() const;
    /// Marks `key` (and everything under it) as read.
    void ignore(std::string_view key) const;

private:
    friend class TokenReader;
    friend class Writer;
    explicit Dict(std::shared_ptr<detail::DictData> data);
    const detail::Entry* findEntry(std::string_view key) const; // records the query, marks nothing read
    const detail::Entry& requireEntry(std::string_view key) const;
    TokenReader valueReader(std::string_view key) const; // requires a value entry; marks it read
    /// The list under `key`, after an optional `List<type>` word, read by read(TokenReader&).
    template <class T, class Read>
    std::vector<T> typedList(std::string_view key, std::string_view type, Read read) const;
    std::string fullKey(std::string_view key) const;
    // For Writer: access without marking entries read.
    Dict peekSubDict(std::string_view key) const;
    std::vector<Token> peekTokens(std::string_view key) const;

    std::shared_ptr<detail::DictData> data_;
};

/// A list file (polyMesh points/faces/owner/neighbour/boundary): header and a reader over the body.
struct ListFile {
    std::optional<Header> header;
    TokenReader body;
};

/// Reads a list file. Throws IOError if it cannot be read, InputError for a malformed or binary header.
ListFile readListFile(const std::filesystem::path& file);

/// Reads a whole file into a string; IOError if missing (mentioning a .gz sibling) or unreadable.
std::string readTextFile(const std::filesystem::path& file);

} // namespace dfdrl::foam
