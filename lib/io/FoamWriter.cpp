#include "io/FoamWriter.hpp"

#include "io/AtomicFile.hpp"

#include <fstream>
#include <iterator>
#include <unistd.h>

namespace dfdrl::foam {

namespace {

constexpr std::size_t keywordWidth = 16;  // OpenFOAM's entry indentation
constexpr std::size_t headerWidth = 12;   // ... and that of the FoamFile header
constexpr std::size_t inlineListMax = 10; // lists this short go on one line, as OpenFOAM writes them

const char* const banner =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  File written by dfdrl in OpenFOAM's ASCII format (FoamFile version 2.0)\n"
    "\\*---------------------------------------------------------------------------*/\n";
const char* const separator =
    "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
const char* const closing =
    "// ************************************************************************* //\n";

std::string wordOrQuoted(std::string_view s) {
    return isValidWord(s) ? std::string(s) : quote(s);
}

} // namespace

Writer::Writer(int precision) : precision_(precision) {
    if (precision < 0 || precision > 30)
        throw Error(
            fmt::format("foam::Writer: precision {} outside [0, 30] (0 = shortest round-trip)", precision));
}

std::string Writer::formatScalar(Scalar x) const {
    return precision_ == 0 ? fmt::format("{}", x) : fmt::format("{:.{}g}", x, precision_);
}

void Writer::append(Scalar x) {
    if (precision_ == 0)
        fmt::format_to(std::back_inserter(out_), "{}", x);
    else
        fmt::format_to(std::back_inserter(out_), "{:.{}g}", x, precision_);
}

void Writer::append(const Vector& v) {
    out_ += '(';
    append(v.x());
    out_ += ' ';
    append(v.y());
    out_ += ' ';
    append(v.z());
    out_ += ')';
}

void Writer::indent() {
    out_.append(static_cast<std::size_t>(4 * level_), ' ');
}

void Writer::keyword(std::string_view key) {
    indent();
    const std::string k = wordOrQuoted(key);
    out_ += k;
    out_.append(k.size() < keywordWidth ? keywordWidth - k.size() : 1, ' ');
}

void Writer::header(const Header& h) {
    out_ += banner;
    out_ += "FoamFile\n{\n";
    const auto line = [this](std::string_view key, const std::string& value) {
        out_ += "    ";
        out_ += key;
        out_.append(headerWidth - key.size(), ' ');
        out_ += value;
        out_ += ";\n";
    };
    line("version", h.version.empty() ? std::string("2.0") : h.version);
    line("format", h.format.empty() ? std::string("ascii") : h.format);
    line("class", h.className.empty() ? std::string("dictionary") : wordOrQuoted(h.className));
    if (!h.note.empty())
        line("note", quote(h.note));
    if (!h.location.empty())
        line("location", quote(h.location));
    line("object", wordOrQuoted(h.object));
    out_ += "}\n";
    out_ += separator;
    out_ += '\n';
}

void Writer::footer() {
    out_ += '\n';
    out_ += closing;
}

void Writer::blankLine() {
    out_ += '\n';
}

void Writer::entry(std::string_view key, std::string_view rawValue) {
    keyword(key);
    out_ += rawValue;
    out_ += ";\n";
}

void Writer::rawDict(std::string_view key, std::string_view rawBody) {
    keyword(key);
    out_ += rawBody;
    out_ += '\n';
}

void Writer::word(std::string_view key, std::string_view value) {
    entry(key, value);
}

void Writer::text(std::string_view key, std::string_view value) {
    entry(key, quote(value));
}

void Writer::scalar(std::string_view key, Scalar value) {
    keyword(key);
    append(value);
    out_ += ";\n";
}

void Writer::label(std::string_view key, Label value) {
    entry(key, fmt::format("{}", value));
}

void Writer::vector(std::string_view key, const Vector& value) {
    keyword(key);
    append(value);
    out_ += ";\n";
}

void Writer::boolean(std::string_view key, bool value) {
    entry(key, value ? "true" : "false");
}

void Writer::dimensions(std::string_view key, const Dimensions& d) {
    keyword(key);
    out_ += '[';
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (i > 0)
            out_ += ' ';
        fmt::format_to(std::back_inserter(out_), "{}", d[i]); // exponents: shortest form ("0", "-1", "0.5")
    }
    out_ += "];\n";
}

void Writer::wordList(std::string_view key, std::span<const std::string> words) {
    keyword(key);
    fmt::format_to(std::back_inserter(out_), "{}(", words.size());
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0)
            out_ += ' ';
        out_ += wordOrQuoted(words[i]);
    }
    out_ += ");\n";
}

void Writer::uniformField(std::string_view key, Scalar value) {
    keyword(key);
    out_ += "uniform ";
    append(value);
    out_ += ";\n";
}

void Writer::uniformField(std::string_view key, const Vector& value) {
    keyword(key);
    out_ += "uniform ";
    append(value);
    out_ += ";\n";
}

template <class T>
void Writer::nonuniformList(std::string_view key, std::string_view type, std::span<const T> values) {
    keyword(key);
    fmt::format_to(std::back_inserter(out_), "nonuniform List<{}> ", type);
    if (values.size() <= inlineListMax) {
        fmt::format_to(std::back_inserter(out_), "{}(", values.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0)
                out_ += ' ';
            append(values[i]);
        }
        out_ += ");\n";
        return;
    }
    fmt::format_to(std::back_inserter(out_), "\n{}\n(\n", values.size());
    for (const T& v : values) {
        append(v);
        out_ += '\n';
    }
    out_ += ")\n;\n";
}

void Writer::nonuniformField(std::string_view key, std::span<const Scalar> values) {
    nonuniformList(key, "scalar", values);
}

void Writer::nonuniformField(std::string_view key, std::span<const Vector> values) {
    nonuniformList(key, "vector", values);
}

void Writer::field(std::string_view key, std::span<const Scalar> values) {
    bool uniform = !values.empty();
    for (std::size_t i = 1; uniform && i < values.size(); ++i)
        uniform = values[i] == values[0];
    if (uniform)
        uniformField(key, values[0]);
    else
        nonuniformField(key, values);
}

void Writer::field(std::string_view key, std::span<const Vector> values) {
    bool uniform = !values.empty();
    for (std::size_t i = 1; uniform && i < values.size(); ++i)
        uniform = values[i] == values[0];
    if (uniform)
        uniformField(key, values[0]);
    else
        nonuniformField(key, values);
}

void Writer::beginDict(std::string_view key) {
    indent();
    out_ += wordOrQuoted(key);
    out_ += '\n';
    indent();
    out_ += "{\n";
    ++level_;
}

void Writer::endDict() {
    if (level_ == 0)
        throw Error("foam::Writer: endDict() without beginDict()");
    --level_;
    indent();
    out_ += "}\n";
}

void Writer::dict(const Dict& d) {
    for (const std::string& key : d.keys()) {
        const std::string k = d.isPattern(key) ? quote(key) : wordOrQuoted(key); // a pattern stays quoted
        indent();
        out_ += k;
        if (d.isDict(key)) {
            out_ += '\n';
            indent();
            out_ += "{\n";
            ++level_;
            dict(d.peekSubDict(key));
            endDict();
            continue;
        }
        out_.append(k.size() < keywordWidth ? keywordWidth - k.size() : 1, ' ');
        // Spaces between tokens, except inside brackets and in compact lists `N(...)`, `N{x}`.
        const std::vector<Token> tokens = d.peekTokens(key);
        std::vector<bool> braceIsCompact; // for each open '{': whether it follows a list size
        for (std::size_t i = 0; i < tokens.size(); ++i) {
            const Token& t = tokens[i];
            const bool closesCompact = t.isPunct('}') && !braceIsCompact.empty() && braceIsCompact.back();
            if (i > 0) {
                const Token& prev = tokens[i - 1];
                const bool afterOpen = prev.isPunct('(') || prev.isPunct('[') ||
                                       (prev.isPunct('{') && i >= 2 && tokens[i - 2].isInteger());
                const bool beforeClose = t.isPunct(')') || t.isPunct(']') || t.isPunct(';') || closesCompact;
                const bool compactList = prev.isInteger() && (t.isPunct('(') || t.isPunct('{'));
                if (!afterOpen && !beforeClose && !compactList)
                    out_ += ' ';
            }
            if (t.isPunct('{'))
                braceIsCompact.push_back(i > 0 && tokens[i - 1].isInteger());
            else if (t.isPunct('}') && !braceIsCompact.empty())
                braceIsCompact.pop_back();
            out_ += t.str();
        }
        out_ += ";\n";
    }
}

void Writer::list(std::span<const Label> values) {
    fmt::format_to(std::back_inserter(out_), "\n{}\n(\n", values.size());
    for (const Label v : values)
        fmt::format_to(std::back_inserter(out_), "{}\n", v);
    out_ += ")\n";
}

void Writer::list(std::span<const Scalar> values) {
    fmt::format_to(std::back_inserter(out_), "\n{}\n(\n", values.size());
    for (const Scalar v : values) {
        append(v);
        out_ += '\n';
    }
    out_ += ")\n";
}

void Writer::list(std::span<const Vector> values) {
    fmt::format_to(std::back_inserter(out_), "\n{}\n(\n", values.size());
    for (const Vector& v : values) {
        append(v);
        out_ += '\n';
    }
    out_ += ")\n";
}

void Writer::faceList(std::span<const Label> offsets, std::span<const Label> values) {
    const std::size_t n = offsets.empty() ? 0 : offsets.size() - 1;
    fmt::format_to(std::back_inserter(out_), "\n{}\n(\n", n);
    for (std::size_t f = 0; f < n; ++f) {
        fmt::format_to(std::back_inserter(out_), "{}(", offsets[f + 1] - offsets[f]);
        for (Label i = offsets[f]; i < offsets[f + 1]; ++i) {
            if (i > offsets[f])
                out_ += ' ';
            fmt::format_to(std::back_inserter(out_), "{}", values[static_cast<std::size_t>(i)]);
        }
        out_ += ")\n";
    }
    out_ += ")\n";
}

void Writer::beginList(Label size) {
    out_ += '\n';
    indent();
    fmt::format_to(std::back_inserter(out_), "{}\n", size);
    indent();
    out_ += "(\n";
    ++level_;
}

void Writer::endList() {
    if (level_ == 0)
        throw Error("foam::Writer: endList() without beginList()");
    --level_;
    indent();
    out_ += ")\n";
}

void Writer::writeFile(const std::filesystem::path& file) const {
    if (level_ != 0)
        throw Error(fmt::format("foam::Writer: writing {} with {} dictionaries or lists still open",
                                file.string(), level_));
    writeFileAtomically(file, out_);
}

} // namespace dfdrl::foam
