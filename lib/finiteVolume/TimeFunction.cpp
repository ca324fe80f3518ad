#include "finiteVolume/TimeFunction.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/Error.hpp"

namespace dfdrl {

namespace {

using Value = Eigen::VectorXd;

Value readValue(foam::TokenReader& r, int nComponents) {
    if (nComponents == 1)
        return Value::Constant(1, r.readScalar());
    const Vector v = r.readVector();
    return Eigen::Map<const Value>(v.data(), 3);
}

Value finiteValue(foam::TokenReader& r, int nComponents) {
    const Value v = readValue(r, nComponents);
    if (!v.allFinite())
        throw r.error(nComponents == 1
                          ? fmt::format("expected a finite number, found {}", v[0])
                          : fmt::format("expected a finite vector, found ({} {} {})", v[0], v[1], v[2]));
    return v;
}

/// A value entry of a coefficients' dictionary.
Value coefficient(const foam::Dict& coeffs, const std::string& key, int nComponents) {
    foam::TokenReader r = coeffs.reader(key);
    const Value v = finiteValue(r, nComponents);
    r.expectEnd();
    return v;
}

const foam::Dict& requireCoeffs(const foam::Dict* coeffs, foam::TokenReader& r, const char* type) {
    if (!coeffs)
        throw r.error(fmt::format("'{}' needs its coefficients: a dictionary {}Coeffs beside the entry, or "
                                  "the entry as a dictionary with `type {};`",
                                  type, r.key(), type));
    return *coeffs;
}

/// A list of pairs `((a b) (a b) ...)`, at least one; readPair reads the inside of each.
template <class ReadPair> void readPairs(foam::TokenReader& r, const char* whenEmpty, ReadPair&& readPair) {
    r.expectPunct('(');
    bool any = false;
    while (!r.peek().isPunct(')')) {
        r.expectPunct('(');
        readPair();
        r.expectPunct(')');
        any = true;
    }
    r.expectPunct(')');
    if (!any)
        throw r.error(whenEmpty);
}

class Constant : public TimeFunction {
public:
    explicit Constant(Value v) : v_(std::move(v)) {}
    Value value(double) const override { return v_; }

private:
    Value v_;
};

/// (time value) pairs, linear in between, the end values outside.
class Table : public TimeFunction {
public:
    Table(foam::TokenReader& r, int nComponents) {
        readPairs(r, "a table needs at least one (time value) pair", [&] {
            const double t = r.readScalar();
            if (!std::isfinite(t) || (!times_.empty() && t <= times_.back()))
                throw r.error(fmt::format("table times must be finite and increasing; {} follows {}", t,
                                          times_.empty() ? 0.0 : times_.back()));
            times_.push_back(t);
            values_.push_back(finiteValue(r, nComponents));
        });
    }
    Value value(double t) const override {
        if (t <= times_.front())
            return values_.front();
        if (t >= times_.back())
            return values_.back();
        const std::size_t i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
        const double s = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
        return (1.0 - s) * values_[i - 1] + s * values_[i];
    }

private:
    std::vector<double> times_;
    std::vector<Value> values_;
};

/// Σ c_i t^e_i over (coefficient exponent) pairs.
class Polynomial : public TimeFunction {
public:
    Polynomial(foam::TokenReader& r, int nComponents) {
        readPairs(r, "a polynomial needs at least one (coefficient exponent) pair", [&] {
            coefficients_.push_back(finiteValue(r, nComponents));
            exponents_.push_back(r.readScalar());
            if (!std::isfinite(exponents_.back()))
                throw r.error("the exponent must be finite");
        });
    }
    Value value(double t) const override {
        Value v = Value::Zero(coefficients_.front().size());
        for (std::size_t i = 0; i < coefficients_.size(); ++i)
            v += coefficients_[i] * std::pow(t, exponents_[i]);
        return v;
    }

private:
    std::vector<Value> coefficients_;
    std::vector<double> exponents_;
};

/// amplitude · wave(frequency (t − t0)) · scale + level, wave of period 1.
class Periodic : public TimeFunction {
public:
    Periodic(const foam::Dict& c, int nComponents, bool square)
        : amplitude_(c.finiteScalar("amplitude")), frequency_(c.finiteScalar("frequency")),
          t0_(c.finiteScalarOr("t0", 0.0)), markShare_(0.5), square_(square),
          scale_(coefficient(c, "scale", nComponents)), level_(coefficient(c, "level", nComponents)) {
        if (square) {
            const double markSpace = c.finiteScalarOr("markSpace", 1.0);
            if (markSpace <= 0.0)
                throw c.error("markSpace", "markSpace must be positive");
            markShare_ = markSpace / (1.0 + markSpace);
        }
    }
    Value value(double t) const override {
        const double phase = frequency_ * (t - t0_);
        const double wave =
            square_ ? (phase - std::floor(phase) < markShare_ ? 1.0 : -1.0) : std::sin(2.0 * M_PI * phase);
        return amplitude_ * wave * scale_ + level_;
    }

private:
    double amplitude_, frequency_, t0_, markShare_;
    bool square_;
    Value scale_, level_;
};

std::string tokenText(const foam::Token& t) {
    return t.type == foam::TokenType::string ? "\"" + t.text + "\"" : t.text;
}

std::string entryText(const foam::Dict& d, const std::string& key) {
    std::string s;
    for (const foam::Token& t : d.tokens(key))
        s += (s.empty() ? "" : " ") + tokenText(t);
    return s;
}

std::string dictText(const foam::Dict& d) {
    std::string s = "{";
    for (const std::string& k : d.keys())
        s += " " + k + " " + entryText(d, k) + ";";
    return s + " }";
}

} // namespace

std::unique_ptr<TimeFunction> constantTimeFunction(const Eigen::VectorXd& value) {
    return std::make_unique<Constant>(value);
}

TimeFunctionRegistry& timeFunctions() {
    static TimeFunctionRegistry registry = [] {
        TimeFunctionRegistry r("time function");
        r.add("constant", [](foam::TokenReader& rest, const foam::Dict* coeffs, int nc) {
            if (coeffs) { // the dictionary form: `key { type constant; value 1.5; }`
                Value v = coefficient(*coeffs, "value", nc);
                return std::make_unique<Constant>(std::move(v));
            }
            return std::make_unique<Constant>(finiteValue(rest, nc));
        });
        r.add("table", [](foam::TokenReader& rest, const foam::Dict*, int nc) {
            return std::make_unique<Table>(rest, nc);
        });
        r.add("polynomial", [](foam::TokenReader& rest, const foam::Dict*, int nc) {
            return std::make_unique<Polynomial>(rest, nc);
        });
        r.add("sine", [](foam::TokenReader& rest, const foam::Dict* coeffs, int nc) {
            return std::make_unique<Periodic>(requireCoeffs(coeffs, rest, "sine"), nc, false);
        });
        r.add("square", [](foam::TokenReader& rest, const foam::Dict* coeffs, int nc) {
            return std::make_unique<Periodic>(requireCoeffs(coeffs, rest, "square"), nc, true);
        });
        return r;
    }();
    return registry;
}

TimeFunctionEntry readTimeFunction(const foam::Dict& d, const std::string& key, int nComponents) {
    TimeFunctionEntry e;
    if (d.isDict(key)) { // `key { type sine; ... }`
        const foam::Dict sub = d.subDict(key);
        foam::TokenReader none = sub.reader("type"); // nothing follows the type in this form
        const std::string type = none.readWord();
        none.expectEnd();
        e.function = timeFunctions().create(type, sub.location("type"), none, &sub, nComponents);
        sub.checkAllRead(); // before dictText, which reads every key
        e.entries.emplace_back(key, dictText(sub));
        return e;
    }
    e.entries.emplace_back(key, entryText(d, key));
    foam::TokenReader r = d.reader(key);
    const foam::TokenView first = r.peek();
    const bool nonFinite = first.isWord("nan") || first.isWord("inf") || first.isWord("-inf");
    if (!first.isWord() || nonFinite) { // a bare value: `key 1.5;` or `key (1 0 0);`
        e.function = std::make_unique<Constant>(finiteValue(r, nComponents));
        r.expectEnd();
        return e;
    }
    const std::string type = r.readWord();
    const std::string coeffsKey = key + "Coeffs";
    std::optional<foam::Dict> coeffs;
    if (d.isDict(coeffsKey))
        coeffs = d.subDict(coeffsKey);
    e.function = timeFunctions().create(type, r.location(), r, coeffs ? &*coeffs : nullptr, nComponents);
    r.expectEnd();
    if (coeffs) {
        coeffs->checkAllRead(); // a type that takes no coefficients read none of them
        e.entries.emplace_back(coeffsKey, dictText(*coeffs));
    }
    return e;
}

} // namespace dfdrl
