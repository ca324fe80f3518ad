#pragma once
// The command line every application shares, in OpenFOAM's habits:
//   app [-case DIR] [-help] [app-specific options]
// runApplication() prints a banner, catches dfdrl::Error (and anything else) and returns non-zero.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dfdrl {

struct ApplicationOption {
    std::string name; // without the dash, e.g. "resume"
    bool takesValue;  // -name VALUE, or a flag
    std::string help;
};

struct ApplicationArgs {
    std::filesystem::path caseDir = ".";
    std::map<std::string, std::string> options; // flags map to ""
    bool has(const std::string& name) const { return options.count(name) > 0; }
    std::string get(const std::string& name, const std::string& fallback = "") const {
        auto it = options.find(name);
        return it == options.end() ? fallback : it->second;
    }
    /// The option's value as a finite number, or the fallback when absent; InputError if not a number.
    double number(const std::string& name, double fallback) const;
    /// The same, required to be > 0.
    double positiveNumber(const std::string& name, double fallback) const;
};

/// The whole of `text` as a finite number, or nothing.
std::optional<double> parseNumber(std::string_view text);

int runApplication(int argc, char** argv, const std::string& name, const std::string& description,
                   const std::vector<ApplicationOption>& options,
                   const std::function<int(const ApplicationArgs&)>& body);

} // namespace dfdrl
