#include "postProcessing/FunctionObject.hpp"

#include <algorithm>
#include <cctype>

#include "io/AtomicFile.hpp"
#include "postProcessing/FieldAverage.hpp"
#include "postProcessing/ForceCoeffs.hpp"
#include "postProcessing/Probes.hpp"
#include "postProcessing/SensorLayout.hpp"

namespace dfdrl {

DatFile::DatFile(const std::filesystem::path& file, const std::vector<std::string>& headerLines,
                 const std::vector<std::string>& columns)
    : path_(file) {
    for (const std::string& line : headerLines)
        header_ += "# " + line + '\n';
    header_ += fmt::format("# {}\n", fmt::join(columns, "\t"));
}

void DatFile::writeRow(double time, const std::vector<double>& values) {
    if (!out_.is_open()) {
        std::filesystem::create_directories(path_.parent_path());
        out_.open(path_, std::ios::trunc);
        if (!out_)
            throw IOError(fmt::format("cannot write '{}'", path_.string()));
        out_ << header_;
    }
    out_ << fmt::format("{:.10g}", time);
    for (double v : values)
        out_ << '\t' << fmt::format("{:.10g}", v);
    out_ << '\n';
    out_.flush(); // a crash or a stop must not lose the rows already computed
    if (!out_)    // a full disk: stop the run rather than go on with a history that has gaps
        throw IOError(systemError(path_, "write failed"));
}

void checkFunctionObjectName(const Dictionary& functions, const std::string& name) {
    const auto wordStart = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    const bool word =
        !name.empty() && wordStart(name.front()) &&
        std::all_of(name.begin(), name.end(), [&](char c) { return wordStart(c) || c == '-' || c == '.'; });
    if (!word)
        throw functions.error(name,
                              fmt::format("'{}' is not a valid function name: it names the folder "
                                          "postProcessing/<name>, so use letters, digits, '_', '-' and '.', "
                                          "starting with a letter, a digit or '_'",
                                          name));
}

void registerStandardFunctionObjects(FunctionObjectRegistry& r) {
    r.add("forceCoeffs", [](const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx) {
        return std::make_unique<ForceCoeffs>(name, ForceCoeffsSettings::read(d), ctx);
    });
    r.add("probes", [](const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx) {
        return std::make_unique<Probes>(name, d, ctx);
    });
    r.add("fieldAverage", [](const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx) {
        return std::make_unique<FieldAverage>(name, d, ctx);
    });
    r.add("sensors", [](const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx) {
        return std::make_unique<Sensors>(name, d, ctx);
    });
}

FunctionObjectRegistry& functionObjects() {
    static FunctionObjectRegistry registry = [] {
        FunctionObjectRegistry r("function object type");
        registerStandardFunctionObjects(r);
        return r;
    }();
    return registry;
}

} // namespace dfdrl
