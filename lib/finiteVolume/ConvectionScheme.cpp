#include "finiteVolume/ConvectionScheme.hpp"

#include <sstream>

#include "core/Error.hpp"

namespace dfdrl {

ConvectionScheme ConvectionScheme::parse(const std::string& spec) {
    std::istringstream in(spec);
    std::string word, rest;
    in >> word;
    const auto invalid = [&](const std::string& why) {
        return InputError(
            fmt::format("{}'{}'; valid choices are: linear, linearUpwind, LUST, limitedLinearV <k> "
                        "with 0 < k <= 1",
                        why, spec));
    };
    ConvectionScheme s;
    if (word == "linear")
        s.kind = ConvectionKind::linear;
    else if (word == "linearUpwind")
        s.kind = ConvectionKind::linearUpwind;
    else if (word == "LUST")
        s.kind = ConvectionKind::LUST;
    else if (word == "limitedLinearV") {
        s.kind = ConvectionKind::limitedLinearV;
        if (!(in >> s.k) || !(s.k > 0.0 && s.k <= 1.0))
            throw invalid("limitedLinearV needs its coefficient k in (0, 1]: ");
    } else {
        throw invalid("unknown convection scheme ");
    }
    // OpenFOAM writes the gradient the upwind-biased schemes use: `linearUpwind grad(U)`; ours is U's.
    if ((s.kind == ConvectionKind::linearUpwind || s.kind == ConvectionKind::LUST) && in >> rest &&
        rest != "grad(U)")
        throw invalid("the gradient of '" + rest + "' is not U's in ");
    if (in >> rest)
        throw invalid("unexpected '" + rest + "' in ");
    return s;
}

std::string ConvectionScheme::name() const {
    switch (kind) {
    case ConvectionKind::linear:
        return "linear";
    case ConvectionKind::linearUpwind:
        return "linearUpwind";
    case ConvectionKind::LUST:
        return "LUST";
    case ConvectionKind::limitedLinearV:
        return fmt::format("limitedLinearV {:g}", k);
    }
    return "?";
}

} // namespace dfdrl
