#pragma once
// Writing OpenFOAM's ASCII file format, in the layout OpenFOAM itself writes (banner, FoamFile header,
// keywords padded to 16 columns, 4-space indentation), so that OpenFOAM's tools and ParaView read it.
//
//   foam::Writer w;                       // precision 0: shortest text that reads back bit-exactly
//   w.header({.className = "volScalarField", .location = "0", .object = "p"});
//   w.dimensions("dimensions", {0, 2, -2, 0, 0, 0, 0});
//   w.field("internalField", p);          // `uniform X` when all values are equal, else nonuniform
//   w.beginDict("boundaryField");
//   w.beginDict("inlet");  w.word("type", "zeroGradient");  w.endDict();
//   w.endDict();
//   w.footer();
//   w.writeFile(caseDir / "0/p");         // atomically: written next to it, then renamed
//
// precision > 0 writes numbers like OpenFOAM's writePrecision (printf "%.<precision>g").
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/Types.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl::foam {

class Writer {
public:
    /// precision 0: shortest round-trip representation; else significant digits (OpenFOAM's writePrecision).
    explicit Writer(int precision = 0);

    /// The OpenFOAM banner, the FoamFile dictionary and the separator line.
    void header(const Header& header);
    /// The closing separator line.
    void footer();

    // Entries of the current dictionary: `keyword<padding>value;`.  A keyword that is not a valid word (such
    // as the pattern "(inlet|outlet)") is written in quotes.
    void entry(std::string_view key, std::string_view rawValue);  // value written as given
    void rawDict(std::string_view key, std::string_view rawBody); // `key { ... }` with the braces given
    void word(std::string_view key, std::string_view value);
    void text(std::string_view key, std::string_view value); // quoted
    void scalar(std::string_view key, Scalar value);
    void label(std::string_view key, Label value);
    void vector(std::string_view key, const Vector& value);
    void boolean(std::string_view key, bool value); // true / false
    void dimensions(std::string_view key, const Dimensions& d);
    void wordList(std::string_view key, std::span<const std::string> words); // N(a b c)
    void uniformField(std::string_view key, Scalar value);
    void uniformField(std::string_view key, const Vector& value);
    void nonuniformField(std::string_view key, std::span<const Scalar> values);
    void nonuniformField(std::string_view key, std::span<const Vector> values);
    /// `uniform` when the values are all equal (and there is at least one), else `nonuniform`.
    void field(std::string_view key, std::span<const Scalar> values);
    void field(std::string_view key, std::span<const Vector> values);
    void beginDict(std::string_view key);
    void endDict();
    /// All entries of a parsed dictionary (values as their tokens), without marking them read.
    void dict(const Dict& d);

    // Bare lists, the body of a list file (polyMesh points/faces/owner/neighbour): one entry per line.
    void list(std::span<const Label> values);
    void list(std::span<const Scalar> values);
    void list(std::span<const Vector> values);
    /// Faces `N ( 4(a b c d) ... )`: face i is values[offsets[i] .. offsets[i+1]).
    void faceList(std::span<const Label> offsets, std::span<const Label> values);
    /// `N (` ... `)` around a list of dictionaries written with beginDict/endDict (polyMesh boundary).
    void beginList(Label size);
    void endList();
    void blankLine();

    /// A number as this writer writes it.
    std::string formatScalar(Scalar x) const;
    const std::string& str() const { return out_; }
    /// Writes str() to `file` (creating its directory) through a temporary file renamed into place.
    void writeFile(const std::filesystem::path& file) const;

private:
    void indent();
    void keyword(std::string_view key);
    void append(Scalar x);
    void append(const Vector& v);
    /// `key nonuniform List<type> N ( ... );`, inline up to inlineListMax entries, else one per line.
    template <class T>
    void nonuniformList(std::string_view key, std::string_view type, std::span<const T> values);

    int precision_;
    int level_ = 0;
    std::string out_;
};

} // namespace dfdrl::foam
