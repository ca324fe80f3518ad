#include "core/Application.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Version.hpp"

namespace dfdrl {

std::optional<double> parseNumber(std::string_view text) {
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

double ApplicationArgs::number(const std::string& name, double fallback) const {
    if (!has(name))
        return fallback;
    const std::optional<double> value = parseNumber(get(name));
    if (!value)
        throw InputError(fmt::format("option -{}: '{}' is not a number", name, get(name)));
    return *value;
}

double ApplicationArgs::positiveNumber(const std::string& name, double fallback) const {
    const double value = number(name, fallback);
    if (!(value > 0.0))
        throw InputError(fmt::format("option -{}: must be positive, not {}", name, value));
    return value;
}

namespace {

void printUsage(const std::string& name, const std::string& description,
                const std::vector<ApplicationOption>& options) {
    std::printf("Usage: %s [OPTIONS]\n\n%s\n\nOptions:\n", name.c_str(), description.c_str());
    std::printf("  %-22s %s\n", "-case DIR", "case folder (default: the current folder)");
    for (const auto& o : options)
        std::printf("  %-22s %s\n", (o.takesValue ? "-" + o.name + " VALUE" : "-" + o.name).c_str(),
                    o.help.c_str());
    std::printf("  %-22s %s\n", "-noBanner", "no banner before the output (for scripts that read it)");
    std::printf("  %-22s %s\n", "-help", "print this and exit");
}

} // namespace

int runApplication(int argc, char** argv, const std::string& name, const std::string& description,
                   const std::vector<ApplicationOption>& options,
                   const std::function<int(const ApplicationArgs&)>& body) {
    ApplicationArgs args;
    bool banner = true;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) == 0)
            a = a.substr(1); // accept --option as well as -option
        if (a == "-help" || a == "-h") {
            printUsage(name, description, options);
            return 0;
        }
        if (a == "-noBanner") {
            banner = false;
            continue;
        }
        if (a == "-case") {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s: -case needs a folder\n", name.c_str());
                return 2;
            }
            args.caseDir = argv[++i];
            continue;
        }
        bool known = false;
        for (const auto& o : options)
            if (a == "-" + o.name) {
                known = true;
                if (o.takesValue) {
                    if (i + 1 >= argc) {
                        std::fprintf(stderr, "%s: -%s needs a value\n", name.c_str(), o.name.c_str());
                        return 2;
                    }
                    args.options[o.name] = argv[++i];
                } else {
                    args.options[o.name] = "";
                }
            }
        if (!known) {
            std::fprintf(stderr, "%s: unknown option '%s' (see -help)\n", name.c_str(), argv[i]);
            return 2;
        }
    }
    if (banner) {
        log::info("/*---------------------------------------------------------------------------*\\");
        log::info("  dfdrl {:<20} deep RL for active flow control", name);
        log::info("  Case : {}", std::filesystem::absolute(args.caseDir).lexically_normal().string());
        log::info("  Build: {}", buildVersion());
        log::info("\\*---------------------------------------------------------------------------*/");
    }
    try {
        return body(args);
    } catch (const Error& e) {
        std::fprintf(stderr, "\n%s: error: %s\n", name.c_str(), e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        // the readers and allocations that can be large say what they were doing; this is the rest
        std::fprintf(stderr, "\n%s: error: out of memory (the last lines above show the step)\n",
                     name.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\n%s: unexpected error: %s\n", name.c_str(), e.what());
        return 1;
    }
}

} // namespace dfdrl
