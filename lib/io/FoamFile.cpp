#include "io/FoamFile.hpp"

#include "core/TextMatch.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <unordered_map>

namespace dfdrl::foam {

namespace detail {

struct Entry {
    std::string keyword;
    bool pattern = false;                    // a quoted keyword with regex characters
    std::shared_ptr<const std::regex> regex; // compiled pattern
    int line = 0;                            // of the keyword
    std::shared_ptr<const Source> source;    // the file it was read from
    std::size_t begin = 0;                   // value: [begin, end) of source text
    std::size_t end = 0;
    int valueLine = 0;
    std::shared_ptr<DictData> dict; // set for a sub-dictionary
    mutable bool read = false;
};

struct DictData {
    std::string path; // key path
    std::shared_ptr<const Source> source;
    int line = 0;          // of the opening brace (1 for a file)
    std::size_t depth = 0; // of nesting in its file
    std::vector<Entry> entries;
    std::unordered_map<std::string, std::size_t> index;
    mutable std::set<std::string, std::less<>> queried; // every key asked for, present or not
    std::optional<Header> header;
};

} // namespace detail

using detail::DictData;
using detail::Entry;

namespace {

constexpr int maxIncludeDepth = 8;
// Deeper nesting than any real file has; it bounds the recursion of the readers (no stack overflow).
constexpr std::size_t maxNestingDepth = 64;

std::string joinKey(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

bool hasRegexCharacters(std::string_view s) {
    return s.find_first_of(".*+?()[]{}|^$\\") != std::string_view::npos;
}

void markAllRead(const Entry& e) {
    e.read = true;
    if (e.dict)
        for (const Entry& child : e.dict->entries)
            markAllRead(child);
}

void addEntry(DictData& dict, Entry entry) {
    const auto it = dict.index.find(entry.keyword);
    if (it == dict.index.end()) {
        dict.index.emplace(entry.keyword, dict.entries.size());
        dict.entries.push_back(std::move(entry));
        return;
    }
    Entry& old = dict.entries[it->second];
    if (old.source == entry.source)
        throw InputError(
            SourceLocation{entry.source->file, entry.line, joinKey(dict.path, entry.keyword)},
            fmt::format("duplicate entry '{}' (first defined at line {})", entry.keyword, old.line));
    old = std::move(entry); // an #include'd entry replaced, or replacing an #include'd one (OpenFOAM's rule)
}

void parseEntries(Lexer& lexer, const std::shared_ptr<const Source>& source, DictData& dict, char closing,
                  int openLine, std::string_view openKey, int includeDepth);

std::optional<Header> readHeader(Lexer& lexer, const std::shared_ptr<const Source>& source);

/// An error at an #include directive, which the includes around it pass on unchanged.
struct IncludeError : InputError {
    explicit IncludeError(const InputError& e) : InputError(e) {}
};

void includeFile(const TokenView& directive, Lexer& lexer, const std::shared_ptr<const Source>& source,
                 DictData& dict, int includeDepth) {
    const bool optional = directive.text != "#include";
    const TokenView name = lexer.next();
    if (!name.isString() && !name.isWord())
        throw lexer.error(directive.line, fmt::format("{} needs a file name in quotes, found {}",
                                                      directive.text, name.describe()));
    if (includeDepth >= maxIncludeDepth)
        throw IncludeError(
            lexer.error(directive.line, fmt::format("#include nested more than {} deep (an #include cycle?)",
                                                    maxIncludeDepth)));
    const std::filesystem::path written = name.isString() ? unescape(name.text) : std::string(name.text);
    // a case is a folder that can be copied elsewhere: nothing outside it by an absolute path
    if (written.is_absolute())
        throw lexer.error(directive.line, fmt::format("{} \"{}\": absolute paths are not allowed; give the "
                                                      "path relative to this file",
                                                      directive.text, written.string()));
    const std::filesystem::path file = std::filesystem::path(source->file).parent_path() / written;
    if (!std::filesystem::exists(file)) {
        if (optional)
            return;
        throw lexer.error(directive.line, fmt::format("#include: file '{}' not found", file.string()));
    }
    auto included = std::make_shared<Source>(Source{file.string(), readTextFile(file)});
    Lexer inner(*included);
    try {
        readHeader(inner, included); // a header in an included file is ignored
        parseEntries(inner, included, dict, '\0', 0, "", includeDepth + 1);
    } catch (const IncludeError&) {
        throw;
    } catch (const InputError&) {
        // The message would quote the file's text, which may be anything (#include "../../etc/passwd"):
        // name the place only.
        throw IncludeError(
            lexer.error(directive.line, fmt::format("{} \"{}\": the included file is not a valid "
                                                    "dictionary (the error is at its line {})",
                                                    directive.text, written.string(), inner.line())));
    }
}

/// Reads `keyword value ... ;` or `keyword { ... }` entries into `dict` until `closing` ('}', ')' or '\0'
/// for the end of the text).
void parseEntries(Lexer& lexer, const std::shared_ptr<const Source>& source, DictData& dict, char closing,
                  int openLine, std::string_view openKey, int includeDepth) {
    for (;;) {
        const TokenView t = lexer.next();
        if (t.isEnd()) {
            if (closing == '\0')
                return;
            throw lexer.error(
                openLine, fmt::format("'{}' opened here{} is not closed: no matching '{}' before the end of "
                                      "the file",
                                      closing == '}' ? '{' : '(',
                                      openKey.empty() ? "" : fmt::format(" for '{}'", openKey), closing));
        }
        if (closing != '\0' && t.isPunct(closing))
            return;
        if (t.isPunct(';'))
            continue; // an empty statement
        if (t.isDirective()) {
            if (t.text == "#include" || t.text == "#includeIfPresent" || t.text == "#sinclude") {
                includeFile(t, lexer, source, dict, includeDepth);
                continue;
            }
            throw lexer.error(t.line, fmt::format("directive '{}' is not supported (supported: #include, "
                                                  "#includeIfPresent, #sinclude)",
                                                  t.text));
        }
        if (!t.isWord() && !t.isString())
            throw lexer.error(t.line, fmt::format("expected a keyword, found {}", t.describe()));

        Entry e;
        e.keyword = t.isString() ? unescape(t.text) : std::string(t.text);
        e.line = t.line;
        e.source = source;
        if (t.isString() && hasRegexCharacters(e.keyword)) {
            e.pattern = true;
            try {
                e.regex = std::make_shared<const std::regex>(e.keyword, std::regex::extended);
            } catch (const std::regex_error& err) {
                throw lexer.error(
                    t.line, fmt::format("invalid regular expression \"{}\": {}", e.keyword, err.what()));
            }
        }
        const TokenView first = lexer.peek();
        if (first.isPunct('{')) {
            lexer.next();
            if (dict.depth >= maxNestingDepth)
                throw lexer.error(first.line,
                                  fmt::format("dictionaries nested more than {} deep", maxNestingDepth));
            e.dict = std::make_shared<DictData>();
            e.dict->depth = dict.depth + 1;
            e.dict->path = joinKey(dict.path, e.keyword);
            e.dict->source = source;
            e.dict->line = first.line;
            parseEntries(lexer, source, *e.dict, '}', first.line, e.keyword, includeDepth);
        } else {
            // the value: tokens up to ';' outside brackets
            struct Open {
                char c;
                int line;
            };
            std::vector<Open> open;
            e.begin = first.offset;
            e.valueLine = first.line;
            for (;;) {
                const TokenView v = lexer.next();
                if (v.isEnd())
                    throw lexer.error(open.empty() ? e.line : open.back().line,
                                      open.empty()
                                          ? fmt::format("entry '{}' is not terminated by ';'", e.keyword)
                                          : fmt::format("'{}' opened here in entry '{}' is not closed",
                                                        open.back().c, e.keyword));
                if (v.isDirective())
                    throw lexer.error(v.line,
                                      fmt::format("directive '{}' inside the value of '{}' is not supported",
                                                  v.text, e.keyword));
                if (v.type != TokenType::punctuation)
                    continue;
                const char c = v.text[0];
                if (c == ';' && open.empty()) {
                    e.end = v.offset;
                    break;
                }
                if (c == '(' || c == '[' || c == '{') {
                    if (open.size() >= maxNestingDepth)
                        throw lexer.error(v.line, fmt::format("brackets nested more than {} deep in the "
                                                              "value of '{}'",
                                                              maxNestingDepth, e.keyword));
                    open.push_back({c, v.line});
                } else if (c == ')' || c == ']' || c == '}') {
                    const char expected = c == ')' ? '(' : c == ']' ? '[' : '{';
                    if (open.empty()) {
                        if (c == '}')
                            throw lexer.error(v.line,
                                              fmt::format("missing ';' after the value of '{}' (line {})",
                                                          e.keyword, e.line));
                        throw lexer.error(v.line,
                                          fmt::format("unmatched '{}' in the value of '{}'", c, e.keyword));
                    }
                    if (open.back().c != expected)
                        throw lexer.error(v.line,
                                          fmt::format("'{}' does not match the '{}' opened at line {}", c,
                                                      open.back().c, open.back().line));
                    open.pop_back();
                }
            }
        }
        addEntry(dict, std::move(e));
    }
}

std::string entryText(const Entry& e) {
    Lexer lexer(*e.source, e.begin, e.end, e.valueLine);
    const TokenView t = lexer.next();
    return t.isString() ? unescape(t.text) : std::string(t.text);
}

std::optional<Header> readHeader(Lexer& lexer, const std::shared_ptr<const Source>& source) {
    if (!lexer.peek().isWord("FoamFile"))
        return std::nullopt;
    const TokenView keyword = lexer.next();
    const TokenView open = lexer.next();
    if (!open.isPunct('{'))
        throw lexer.error(open.line, fmt::format("expected '{{' after FoamFile, found {}", open.describe()));
    DictData data;
    data.path = "FoamFile";
    data.source = source;
    data.line = open.line;
    parseEntries(lexer, source, data, '}', open.line, "FoamFile", maxIncludeDepth);
    Header h;
    h.line = keyword.line;
    const auto get = [&](const char* key, std::string& value) {
        const auto it = data.index.find(key);
        if (it != data.index.end())
            value = entryText(data.entries[it->second]);
    };
    get("version", h.version);
    get("format", h.format);
    get("class", h.className);
    get("location", h.location);
    get("object", h.object);
    get("note", h.note);
    if (h.format != "ascii") {
        const auto it = data.index.find("format");
        const int line = data.entries[it->second].line;
        if (h.format == "binary")
            throw InputError(
                SourceLocation{source->file, line, "FoamFile.format"},
                "binary files are not supported, only 'format ascii': set 'writeFormat ascii;' in "
                "system/controlDict and run OpenFOAM's foamFormatConvert");
        throw InputError(SourceLocation{source->file, line, "FoamFile.format"},
                         fmt::format("unknown format '{}' (valid: ascii)", h.format));
    }
    return h;
}

void collectUnread(const DictData& dict, std::vector<std::pair<const Entry*, const DictData*>>& out) {
    for (const Entry& e : dict.entries) {
        if (!e.read && e.pattern)
            continue; // a pattern that matched nothing is a default not needed here
        if (!e.read)
            out.emplace_back(&e, &dict);
        else if (e.dict)
            collectUnread(*e.dict, out);
    }
}

template <class T> T parseNumber(std::string_view s, bool& ok) {
    if (!s.empty() && s[0] == '+')
        s.remove_prefix(1);
    T value{};
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    ok = ec == std::errc() && ptr == s.data() + s.size();
    return value;
}

} // namespace

// --------------------------------------------------------------------------------------------- files

std::string readTextFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
        std::filesystem::path gz = file;
        gz += ".gz";
        if (std::filesystem::exists(gz, ec))
            throw IOError(fmt::format("{}: not found, but {} exists: compressed files are not supported; "
                                      "decompress it with 'gunzip {}'",
                                      file.string(), gz.filename().string(), gz.string()));
        throw IOError(fmt::format("{}: no such file", file.string()));
    }
    if (std::filesystem::is_directory(file, ec))
        throw IOError(fmt::format("{}: is a directory, not a file", file.string()));
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IOError(fmt::format("{}: cannot open for reading", file.string()));
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    std::string text(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
    in.read(text.data(), size);
    if (!in)
        throw IOError(fmt::format("{}: read failed", file.string()));
    return text;
}

ListFile readListFile(const std::filesystem::path& file) {
    auto source = std::make_shared<const Source>(Source{file.string(), readTextFile(file)});
    Lexer lexer(*source);
    std::optional<Header> header = readHeader(lexer, source);
    std::size_t begin = 0;
    int line = 1;
    if (header) {
        begin = lexer.position();
        line = lexer.line();
    }
    return ListFile{std::move(header), TokenReader(source, begin, source->text.size(), line, "")};
}

// --------------------------------------------------------------------------------------------- TokenReader

TokenReader::TokenReader(std::shared_ptr<const Source> source, std::size_t begin, std::size_t end, int line,
                         std::string key)
    : source_(std::move(source)), lexer_(*source_, begin, end, line), key_(std::move(key)), lastLine_(line) {}

bool TokenReader::atEnd() {
    return lexer_.peek().isEnd();
}

TokenView TokenReader::next() {
    const TokenView t = lexer_.next();
    if (!t.isEnd())
        lastLine_ = t.line;
    return t;
}

TokenView TokenReader::peek() {
    return lexer_.peek();
}

SourceLocation TokenReader::location() const {
    return SourceLocation{source_->file, lastLine_, key_};
}

InputError TokenReader::error(const std::string& message) const {
    return InputError(location(), message);
}

InputError TokenReader::errorAt(int line, const std::string& message) const {
    return InputError(SourceLocation{source_->file, line, key_}, message);
}

TokenView TokenReader::expectToken(const char* what) {
    const TokenView t = next();
    if (t.isEnd())
        throw error(
            fmt::format("expected {}, found the end of the {}", what, key_.empty() ? "file" : "value"));
    return t;
}

std::string TokenReader::readWord() {
    const TokenView t = expectToken("a word");
    if (!t.isWord())
        throw error(fmt::format("expected a word, found {}", t.describe()));
    return std::string(t.text);
}

std::string TokenReader::readText() {
    const TokenView t = expectToken("a word or a string");
    if (t.isString())
        return unescape(t.text);
    if (!t.isWord())
        throw error(fmt::format("expected a word or a quoted string, found {}", t.describe()));
    return std::string(t.text);
}

Scalar TokenReader::readScalar() {
    const TokenView t = expectToken("a number");
    if (t.isNumber()) {
        bool ok = false;
        const double v = parseNumber<double>(t.text, ok);
        if (!ok)
            throw error(fmt::format("number '{}' is out of the range of a double", t.text));
        return v;
    }
    if (t.isWord("nan") || t.isWord("-nan"))
        return std::numeric_limits<double>::quiet_NaN();
    if (t.isWord("inf") || t.isWord("+inf"))
        return std::numeric_limits<double>::infinity();
    if (t.isWord("-inf"))
        return -std::numeric_limits<double>::infinity();
    throw error(fmt::format("expected a number, found {}", t.describe()));
}

Label TokenReader::readLabel() {
    const TokenView t = expectToken("an integer");
    if (!t.isInteger())
        throw error(fmt::format("expected an integer, found {}", t.describe()));
    bool ok = false;
    const Label v = parseNumber<Label>(t.text, ok);
    if (!ok)
        throw error(fmt::format("integer {} is out of the range of a label (32 bits)", t.text));
    return v;
}

void TokenReader::expectPunct(char c) {
    const TokenView t = expectToken(fmt::format("'{}'", c).c_str());
    if (!t.isPunct(c))
        throw error(fmt::format("expected '{}', found {}", c, t.describe()));
}

Vector TokenReader::readVector() {
    expectPunct('(');
    Vector v;
    v.x() = readScalar();
    v.y() = readScalar();
    v.z() = readScalar();
    const TokenView t = expectToken("')' closing the vector");
    if (!t.isPunct(')'))
        throw error(fmt::format("a vector has 3 components: expected ')', found {}", t.describe()));
    return v;
}

void TokenReader::checkListSize(Label n, bool uniform, std::size_t minChars) const {
    // Checked before anything is allocated: a wrong size must not take the memory of the machine.
    if (uniform ? n > maxUniformListSize
                : static_cast<std::size_t>(n) > (source_->text.size() - lexer_.position()) / minChars)
        throw error(uniform ? fmt::format("the uniform list size {} is more than the {} allowed", n,
                                          maxUniformListSize)
                            : fmt::format("the list size {} is more than the rest of the file could hold "
                                          "(at least {} characters per entry)",
                                          n, minChars));
}

template <class T, class ReadElement>
std::vector<T> TokenReader::readList(const char* what, std::size_t minChars, ReadElement&& readElement) {
    TokenView t = expectToken(what);
    Label n = -1;
    int sizeLine = t.line;
    if (t.isInteger()) {
        bool ok = false;
        n = parseNumber<Label>(t.text, ok);
        if (!ok || n < 0)
            throw error(fmt::format("bad list size {}", t.text));
        t = expectToken("'(' or '{' after the list size");
        checkListSize(n, t.isPunct('{'), minChars);
        if (t.isPunct('{')) {
            const T value = readElement();
            expectPunct('}');
            return std::vector<T>(static_cast<std::size_t>(n), value);
        }
        if (!t.isPunct('('))
            throw error(fmt::format("expected '(' after the list size {}, found {}", n, t.describe()));
    } else if (!t.isPunct('(')) {
        throw error(fmt::format("expected {} (N ( ... ) or ( ... )), found {}", what, t.describe()));
    }
    const int openLine = t.line;
    std::vector<T> values;
    if (n > 0)
        values.reserve(static_cast<std::size_t>(n));
    for (;;) {
        const TokenView p = lexer_.peek();
        if (p.isPunct(')')) {
            next();
            break;
        }
        if (p.isEnd())
            throw errorAt(openLine, "the list opened here is not closed by ')'");
        values.push_back(readElement());
    }
    if (n >= 0 && static_cast<Label>(values.size()) != n)
        throw errorAt(sizeLine, fmt::format("the list size is given as {}, but the list has {} entries", n,
                                            values.size()));
    return values;
}

std::vector<Scalar> TokenReader::readScalarList() {
    return readList<Scalar>("a list of numbers", 2, [this] { return readScalar(); });
}

std::vector<Label> TokenReader::readLabelList(const LabelRange& range) {
    return readList<Label>("a list of integers", 2, [this, &range] {
        const Label v = readLabel();
        if (v < range.min || v > range.max)
            throw error(fmt::format("{} {} is outside the valid range [{}, {}]", range.what, v, range.min,
                                    range.max));
        return v;
    });
}

std::vector<Vector> TokenReader::readVectorList() {
    return readList<Vector>("a list of vectors", 8, [this] { return readVector(); });
}

std::vector<std::string> TokenReader::readWordList() {
    if (peek().isWord("List<word>"))
        next();
    return readList<std::string>("a list of words", 2, [this] { return readWord(); });
}

CompactLabelLists TokenReader::readLabelListList(const LabelRange& range, Label minSize) {
    CompactLabelLists lists;
    std::vector<Label> sub;
    // Each element is itself a label list; reuse one buffer so that no element allocates.
    const auto readSub = [&]() -> int {
        sub.clear();
        TokenView t = expectToken("a list");
        const int line = t.line;
        Label n = -1;
        if (t.isInteger()) {
            bool ok = false;
            n = parseNumber<Label>(t.text, ok);
            if (!ok || n < 0)
                throw error(fmt::format("bad list size {}", t.text));
            t = expectToken("'('");
            checkListSize(n, t.isPunct('{'), 2);
            if (t.isPunct('{')) {
                const Label v = readLabel();
                expectPunct('}');
                sub.assign(static_cast<std::size_t>(n), v);
                return line;
            }
        }
        if (!t.isPunct('('))
            throw error(fmt::format("expected a list of integers, found {}", t.describe()));
        for (TokenView p = lexer_.peek(); !p.isPunct(')'); p = lexer_.peek()) {
            if (p.isEnd())
                throw errorAt(line, "the list opened here is not closed by ')'");
            sub.push_back(readLabel());
        }
        next();
        if (n >= 0 && static_cast<Label>(sub.size()) != n)
            throw errorAt(line, fmt::format("the list size is given as {}, but the list has {} entries", n,
                                            sub.size()));
        return line;
    };
    const auto append = [&](int line) {
        if (static_cast<Label>(sub.size()) < minSize)
            throw errorAt(line, fmt::format("entry {} has {} values; at least {} are needed", lists.size(),
                                            sub.size(), minSize));
        for (const Label v : sub)
            if (v < range.min || v > range.max)
                throw errorAt(line, fmt::format("entry {}: {} {} is outside the valid range [{}, {}]",
                                                lists.size(), range.what, v, range.min, range.max));
        lists.values.insert(lists.values.end(), sub.begin(), sub.end());
        lists.offsets.push_back(static_cast<Label>(lists.values.size()));
    };

    TokenView t = expectToken("a list of lists");
    const int sizeLine = t.line;
    Label n = -1;
    if (t.isInteger()) {
        bool ok = false;
        n = parseNumber<Label>(t.text, ok);
        if (!ok || n < 0)
            throw error(fmt::format("bad list size {}", t.text));
        t = expectToken("'('");
        checkListSize(n, t.isPunct('{'), 4); // "0() "
        if (t.isPunct('{')) {
            const int line = readSub();
            expectPunct('}');
            for (Label i = 0; i < n; ++i)
                append(line);
            return lists;
        }
    }
    if (!t.isPunct('('))
        throw error(fmt::format("expected a list of lists (N ( ... )), found {}", t.describe()));
    const int openLine = t.line;
    if (n > 0) {
        lists.offsets.reserve(static_cast<std::size_t>(n) + 1);
        lists.values.reserve(
            std::min<std::size_t>(4 * static_cast<std::size_t>(n), source_->text.size() / 2));
    }
    for (;;) {
        const TokenView p = lexer_.peek();
        if (p.isPunct(')')) {
            next();
            break;
        }
        if (p.isEnd())
            throw errorAt(openLine, "the list opened here is not closed by ')'");
        append(readSub());
    }
    if (n >= 0 && lists.size() != n)
        throw errorAt(sizeLine, fmt::format("the list size is given as {}, but the list has {} entries", n,
                                            lists.size()));
    return lists;
}

Dict TokenReader::readDictList() {
    TokenView t = expectToken("a list of dictionaries");
    const int sizeLine = t.line;
    Label n = -1;
    if (t.isInteger()) {
        bool ok = false;
        n = parseNumber<Label>(t.text, ok);
        if (!ok || n < 0)
            throw error(fmt::format("bad list size {}", t.text));
        t = expectToken("'('");
    }
    if (!t.isPunct('('))
        throw error(fmt::format("expected a list of dictionaries (N ( name {{ ... }} ... )), found {}",
                                t.describe()));
    auto data = std::make_shared<DictData>();
    data->path = key_;
    data->source = source_;
    data->line = t.line;
    parseEntries(lexer_, source_, *data, ')', t.line, key_, 0);
    for (const Entry& e : data->entries)
        if (!e.dict)
            throw InputError(SourceLocation{e.source->file, e.line, joinKey(key_, e.keyword)},
                             fmt::format("expected a dictionary '{} {{ ... }}' in the list", e.keyword));
    if (n >= 0 && static_cast<Label>(data->entries.size()) != n)
        throw errorAt(sizeLine, fmt::format("the list size is given as {}, but the list has {} entries", n,
                                            data->entries.size()));
    return Dict(data);
}

void TokenReader::expectEnd() {
    const TokenView t = next();
    if (!t.isEnd())
        throw error(fmt::format("unexpected {} after the value", t.describe()));
}

// --------------------------------------------------------------------------------------------- Dict

Dict::Dict(std::shared_ptr<DictData> data) : data_(std::move(data)) {}

Dict Dict::readFile(const std::filesystem::path& file) {
    return parse(readTextFile(file), file.string());
}

Dict Dict::parse(std::string text, const std::string& fileName) {
    auto source = std::make_shared<const Source>(Source{fileName, std::move(text)});
    auto data = std::make_shared<DictData>();
    data->source = source;
    data->line = 1;
    Lexer lexer(*source);
    data->header = readHeader(lexer, source);
    parseEntries(lexer, source, *data, '\0', 1, "", 0);
    return Dict(data);
}

const std::optional<Header>& Dict::header() const {
    return data_->header;
}
const std::string& Dict::file() const {
    return data_->source->file;
}
const std::string& Dict::path() const {
    return data_->path;
}

std::string Dict::fullKey(std::string_view key) const {
    return joinKey(data_->path, key);
}

const Entry* Dict::findEntry(std::string_view key) const {
    if (data_->queried.find(key) == data_->queried.end())
        data_->queried.emplace(key);
    const auto it = data_->index.find(std::string(key));
    if (it != data_->index.end())
        return &data_->entries[it->second];
    for (auto e = data_->entries.rbegin(); e != data_->entries.rend(); ++e)
        if (e->pattern && std::regex_match(key.begin(), key.end(), *e->regex))
            return &*e;
    return nullptr;
}

const Entry& Dict::requireEntry(std::string_view key) const {
    const Entry* e = findEntry(key);
    if (!e) {
        const std::string similar = closestMatch(key, keys());
        throw InputError(
            SourceLocation{file(), data_->line, fullKey(key)},
            fmt::format("required entry '{}' is missing{}", key,
                        similar.empty() ? "" : fmt::format(" (there is '{}': a typo?)", similar)));
    }
    return *e;
}

bool Dict::has(std::string_view key) const {
    return findEntry(key) != nullptr;
}

bool Dict::isDict(std::string_view key) const {
    const Entry* e = findEntry(key);
    return e && e->dict;
}

bool Dict::isPattern(std::string_view key) const {
    const auto it = data_->index.find(std::string(key));
    return it != data_->index.end() && data_->entries[it->second].pattern;
}

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> k;
    k.reserve(data_->entries.size());
    for (const Entry& e : data_->entries)
        k.push_back(e.keyword);
    return k;
}

Dict Dict::subDict(std::string_view key) const {
    const Entry& e = requireEntry(key);
    if (!e.dict)
        throw InputError(location(key),
                         fmt::format("'{}' is a value, but a dictionary {{ ... }} is expected", key));
    e.read = true;
    return Dict(e.dict);
}

std::optional<Dict> Dict::optionalSubDict(std::string_view key) const {
    if (!has(key))
        return std::nullopt;
    return subDict(key);
}

Dict Dict::peekSubDict(std::string_view key) const {
    const auto it = data_->index.find(std::string(key));
    DFDRL_ASSERT(it != data_->index.end() && data_->entries[it->second].dict);
    return Dict(data_->entries[it->second].dict);
}

std::vector<Token> Dict::peekTokens(std::string_view key) const {
    const auto it = data_->index.find(std::string(key));
    DFDRL_ASSERT(it != data_->index.end());
    const Entry& e = data_->entries[it->second];
    Lexer lexer(*e.source, e.begin, e.end, e.valueLine);
    std::vector<Token> tokens;
    for (TokenView t = lexer.next(); !t.isEnd(); t = lexer.next())
        tokens.push_back(toToken(t));
    return tokens;
}

TokenReader Dict::valueReader(std::string_view key) const {
    const Entry& e = requireEntry(key);
    if (e.dict)
        throw InputError(location(key),
                         fmt::format("'{}' is a dictionary {{ ... }}, but a value is expected", key));
    e.read = true;
    return TokenReader(e.source, e.begin, e.end, e.valueLine, fullKey(key));
}

TokenReader Dict::reader(std::string_view key) const {
    return valueReader(key);
}

std::vector<Token> Dict::tokens(std::string_view key) const {
    TokenReader r = valueReader(key);
    std::vector<Token> tokens;
    for (TokenView t = r.next(); !t.isEnd(); t = r.next())
        tokens.push_back(toToken(t));
    return tokens;
}

std::string Dict::word(std::string_view key) const {
    TokenReader r = valueReader(key);
    std::string w = r.readWord();
    r.expectEnd();
    return w;
}

std::string Dict::wordOr(std::string_view key, const std::string& fallback) const {
    return has(key) ? word(key) : fallback;
}

std::string Dict::text(std::string_view key) const {
    TokenReader r = valueReader(key);
    std::string w = r.readText();
    r.expectEnd();
    return w;
}

Scalar Dict::scalar(std::string_view key) const {
    TokenReader r = valueReader(key);
    const Scalar v = r.readScalar();
    r.expectEnd();
    return v;
}

Scalar Dict::scalarOr(std::string_view key, Scalar fallback) const {
    return has(key) ? scalar(key) : fallback;
}

Label Dict::label(std::string_view key) const {
    TokenReader r = valueReader(key);
    const Label v = r.readLabel();
    r.expectEnd();
    return v;
}

Label Dict::labelOr(std::string_view key, Label fallback) const {
    return has(key) ? label(key) : fallback;
}

Vector Dict::vector(std::string_view key) const {
    TokenReader r = valueReader(key);
    const Vector v = r.readVector();
    r.expectEnd();
    return v;
}

Scalar Dict::finiteScalar(std::string_view key) const {
    const Scalar v = scalar(key);
    if (!std::isfinite(v))
        throw error(key, fmt::format("expected a finite number, found {}", v));
    return v;
}

Scalar Dict::finiteScalarOr(std::string_view key, Scalar fallback) const {
    return has(key) ? finiteScalar(key) : fallback;
}

Vector Dict::finiteVector(std::string_view key) const {
    const Vector v = vector(key);
    if (!v.allFinite())
        throw error(key, fmt::format("expected finite components, found ({} {} {})", v.x(), v.y(), v.z()));
    return v;
}

bool Dict::boolean(std::string_view key) const {
    TokenReader r = valueReader(key);
    const std::string w = r.readWord();
    r.expectEnd();
    if (w == "true" || w == "on" || w == "yes" || w == "y")
        return true;
    if (w == "false" || w == "off" || w == "no" || w == "n")
        return false;
    throw r.error(fmt::format("'{}' is not a switch; valid: true false on off yes no y n", w));
}

bool Dict::booleanOr(std::string_view key, bool fallback) const {
    return has(key) ? boolean(key) : fallback;
}

Dimensions Dict::dimensions(std::string_view key) const {
    TokenReader r = valueReader(key);
    r.expectPunct('[');
    Dimensions d{};
    int n = 0;
    for (TokenView t = r.peek(); !t.isPunct(']'); t = r.peek()) {
        if (n == 7)
            throw r.error("dimensions have 5 or 7 exponents: expected ']'");
        d[n++] = r.readScalar();
    }
    r.next();
    if (n != 7 && n != 5)
        throw r.error(fmt::format("dimensions have 5 or 7 exponents [kg m s K mol A cd], found {}", n));
    r.expectEnd();
    return d;
}

template <class T, class Read>
std::vector<T> Dict::typedList(std::string_view key, std::string_view type, Read read) const {
    TokenReader r = valueReader(key);
    if (r.peek().isWord(type))
        r.next();
    std::vector<T> v = read(r);
    r.expectEnd();
    return v;
}

std::vector<Scalar> Dict::scalarList(std::string_view key) const {
    return typedList<Scalar>(key, "List<scalar>", [](TokenReader& r) { return r.readScalarList(); });
}

std::vector<Label> Dict::labelList(std::string_view key) const {
    return typedList<Label>(key, "List<label>", [](TokenReader& r) { return r.readLabelList(); });
}

std::vector<Vector> Dict::vectorList(std::string_view key) const {
    return typedList<Vector>(key, "List<vector>", [](TokenReader& r) { return r.readVectorList(); });
}

std::vector<std::string> Dict::wordList(std::string_view key) const {
    TokenReader r = valueReader(key);
    std::vector<std::string> v = r.readWordList();
    r.expectEnd();
    return v;
}

namespace {

/// `uniform X` or `nonuniform List<type> N ( ... )` with n entries.
template <class T, class ReadValue, class ReadList>
std::vector<T> readField(TokenReader& r, Label n, const char* listWord, ReadValue&& readValue,
                         ReadList&& readList) {
    const TokenView kind = r.next();
    if (kind.isWord("uniform")) {
        const T v = readValue();
        r.expectEnd();
        return std::vector<T>(static_cast<std::size_t>(n), v);
    }
    if (!kind.isWord("nonuniform"))
        throw r.error(fmt::format("expected 'uniform' or 'nonuniform', found {}", kind.describe()));
    const int line = kind.line;
    if (r.peek().isWord()) {
        const std::string w = r.readWord();
        if (w != listWord)
            throw r.error(fmt::format("expected {} after 'nonuniform', found '{}'", listWord, w));
    }
    std::vector<T> values = readList();
    r.expectEnd();
    if (static_cast<Label>(values.size()) != n)
        throw r.errorAt(line, fmt::format("the field has {} values, but {} are expected", values.size(), n));
    return values;
}

} // namespace

std::vector<Scalar> Dict::scalarField(std::string_view key, Label n) const {
    TokenReader r = valueReader(key);
    return readField<Scalar>(
        r, n, "List<scalar>", [&] { return r.readScalar(); }, [&] { return r.readScalarList(); });
}

std::vector<Vector> Dict::vectorField(std::string_view key, Label n) const {
    TokenReader r = valueReader(key);
    return readField<Vector>(
        r, n, "List<vector>", [&] { return r.readVector(); }, [&] { return r.readVectorList(); });
}

SourceLocation Dict::location(std::string_view key) const {
    const Entry* e = findEntry(key);
    if (e)
        return SourceLocation{e->source->file, e->line, fullKey(key)};
    return SourceLocation{file(), data_->line, fullKey(key)};
}

SourceLocation Dict::location() const {
    return SourceLocation{file(), data_->line, data_->path};
}

InputError Dict::error(std::string_view key, const std::string& message) const {
    return InputError(location(key), message);
}

void Dict::ignore(std::string_view key) const {
    if (const Entry* e = findEntry(key))
        markAllRead(*e);
}

void Dict::checkAllRead() const {
    std::vector<std::pair<const Entry*, const DictData*>> unread;
    collectUnread(*data_, unread);
    if (unread.empty())
        return;
    const auto& [e, dict] = unread.front();
    // Suggest among the keys the program asked for in that dictionary, and the keys it did read.
    std::vector<std::string> candidates;
    for (const std::string& q : dict->queried)
        if (q != e->keyword)
            candidates.push_back(q);
    for (const Entry& other : dict->entries)
        if (other.read)
            candidates.push_back(other.keyword);
    const std::string similar = closestMatch(e->keyword, candidates);
    std::string message = fmt::format("unknown entry '{}' (nothing reads it{})", e->keyword,
                                      similar.empty() ? "" : fmt::format("; did you mean '{}'?", similar));
    if (unread.size() > 1) {
        std::vector<std::string> others;
        for (std::size_t i = 1; i < unread.size() && i < 6; ++i)
            others.push_back(joinKey(unread[i].second->path, unread[i].first->keyword));
        message += fmt::format("; {} more unused: {}{}", unread.size() - 1, fmt::join(others, ", "),
                               unread.size() > 6 ? ", ..." : "");
    }
    throw InputError(SourceLocation{e->source->file, e->line, joinKey(dict->path, e->keyword)}, message);
}

} // namespace dfdrl::foam
