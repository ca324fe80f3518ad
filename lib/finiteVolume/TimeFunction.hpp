#pragma once
// Values that vary in time, written as OpenFOAM's Function1 (v1912 syntax) in a field file's
// patch entry, for a scalar (1 component) or a vector (3):
//
//   Um        1.5;                              a constant (also `constant 1.5`)
//   Um        table ((0 0) (2 1.5) (10 1.5));  linear between the (time value) pairs, clamped
//                                               to the first and last value outside them
//   Um        polynomial ((1.5 0) (-0.1 1));    Σ c t^e over the (coefficient exponent) pairs
//   Um        sine;                             amplitude sin(2π frequency (t − t0)) scale + level,
//   UmCoeffs  { amplitude 0.1; frequency 3; scale 1; level 1.5; t0 0; }        t0 optional (0)
//   Um        square;                           the same with a square wave of ±1 whose positive
//   UmCoeffs  { ...; markSpace 1; }             part is markSpace/(1 + markSpace) of a period (1)
//
// `sine` and `square` take their coefficients from `<key>Coeffs` (v1912) or from the dictionary
// form `Um { type sine; amplitude ...; }` (later OpenFOAM versions).  amplitude, frequency, t0 and
// markSpace are scalars, scale and level of the value's kind.  Types are chosen by name through a
// registry; an unknown one is an error listing the valid ones.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Registry.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl {

class TimeFunction {
public:
    virtual ~TimeFunction() = default;
    /// The value at time t (nComponents entries).
    virtual Eigen::VectorXd value(double t) const = 0;
};

/// A time function with the text it was read from, so that a written field can repeat it.
struct TimeFunctionEntry {
    std::unique_ptr<TimeFunction> function;
    /// (key, raw value) pairs to write back: `key <value>;`, and `keyCoeffs { ... }` when it had one
    /// (a raw value that starts with '{' is a sub-dictionary).
    std::vector<std::pair<std::string, std::string>> entries;
};

/// What a factory reads from: the tokens after the type word (empty for the dictionary forms), the
/// coefficients' dictionary if there is one, and the number of components.
using TimeFunctionRegistry = Registry<TimeFunction, foam::TokenReader&, const foam::Dict*, int>;
TimeFunctionRegistry& timeFunctions();

/// A constant value (what a plain number or vector entry reads as).
std::unique_ptr<TimeFunction> constantTimeFunction(const Eigen::VectorXd& value);

/// Reads the entry `key` of `d` (and `<key>Coeffs` if the form has one) as a time function of
/// nComponents (1 or 3) values; errors name the file, the line and the key.
TimeFunctionEntry readTimeFunction(const foam::Dict& d, const std::string& key, int nComponents);

} // namespace dfdrl
