#include "io/CaseDirectory.hpp"

#include <algorithm>
#include <charconv>

#include "core/Error.hpp"

namespace dfdrl {

CaseDirectory::CaseDirectory(std::filesystem::path root) : root_(std::move(root)) {
    if (!std::filesystem::is_directory(root_))
        throw IOError(fmt::format("case folder '{}' does not exist", root_.string()));
    if (!std::filesystem::is_directory(root_ / "system"))
        throw IOError(fmt::format("'{}' is not a case folder: it has no system/ folder", root_.string()));
}

std::filesystem::path CaseDirectory::postProcessing(const std::string& function, double startTime) const {
    return root_ / "postProcessing" / function / timeName(startTime);
}

std::string CaseDirectory::timeName(double time, int precision) {
    std::string s = fmt::format("{:.{}g}", time, precision);
    return s == "-0" ? "0" : s;
}

std::vector<double> CaseDirectory::times() const {
    std::vector<double> t;
    for (const auto& entry : std::filesystem::directory_iterator(root_)) {
        if (!entry.is_directory())
            continue;
        const std::string name = entry.path().filename().string();
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (ec == std::errc() && ptr == name.data() + name.size())
            t.push_back(value);
    }
    std::sort(t.begin(), t.end());
    return t;
}

double CaseDirectory::latestTime() const {
    const std::vector<double> t = times();
    if (t.empty())
        throw IOError(fmt::format("case '{}' has no time folder (not even 0/)", root_.string()));
    return t.back();
}

} // namespace dfdrl
