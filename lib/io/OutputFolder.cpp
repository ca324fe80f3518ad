#include "io/OutputFolder.hpp"

#include <charconv>
#include <fstream>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace dfdrl {

namespace fs = std::filesystem;

const char* const outputFolderMarker = ".dfdrl-output";

namespace {

/// The program named by `dir`'s marker, or "" without one.
std::string markerOwner(const fs::path& dir) {
    std::ifstream in(dir / outputFolderMarker);
    std::string program;
    std::getline(in, program);
    return program;
}

bool isTimeName(const std::string& name) {
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
    return !name.empty() && ec == std::errc() && ptr == name.data() + name.size();
}

fs::path resolved(const fs::path& path) {
    return fs::weakly_canonical(fs::absolute(path));
}

} // namespace

bool pathIsWithin(const fs::path& inner, const fs::path& outer) {
    const fs::path rel = resolved(inner).lexically_relative(resolved(outer));
    return !rel.empty() && *rel.begin() != "..";
}

void replaceOutputFolder(const fs::path& dir, const std::string& program, const std::string& option) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(dir, ec);
    if (fs::exists(status)) {
        if (!fs::is_directory(status))
            throw InputError(fmt::format("{} '{}' exists and is not a folder: refusing to replace it", option,
                                         dir.string()));
        const bool empty = fs::is_empty(dir);
        if (!empty && markerOwner(dir) != program)
            throw InputError(
                fmt::format("{} '{}' exists and was not made by {} (it has no {} marker naming it): "
                            "refusing to delete it; choose another folder or remove it yourself",
                            option, dir.string(), program, outputFolderMarker));
        if (!empty)
            fs::remove_all(dir);
    }
    fs::create_directories(dir);
    writeFileAtomically(dir / outputFolderMarker, program + "\n# made by " + program +
                                                      ", which may clear this folder on its next run\n");
}

void checkOutputFolderPlace(const fs::path& dir, const fs::path& caseDir, const std::string& option) {
    const fs::path out = resolved(dir), root = resolved(caseDir);
    if (pathIsWithin(root, out))
        throw InputError(fmt::format("{} '{}' is or contains the case '{}': refusing to write there", option,
                                     dir.string(), caseDir.string()));
    if (!pathIsWithin(out, root))
        return;
    const fs::path first = root / *out.lexically_relative(root).begin();
    const std::string name = first.filename().string();
    const bool caseEntry = name == "system" || name == "constant" || isTimeName(name) || name.front() == '.';
    const bool foreignFolder = first != out && fs::is_directory(first) && markerOwner(first).empty();
    if (caseEntry || foreignFolder)
        throw InputError(
            fmt::format("{} '{}' is or lies in '{}', which belongs to the case: choose a new folder "
                        "(e.g. {}/evaluation2) or one outside the case",
                        option, dir.string(), first.string(), caseDir.string()));
}

} // namespace dfdrl
