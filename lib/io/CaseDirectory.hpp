#pragma once
// An OpenFOAM-style case folder: system/ and constant/ for settings (YAML), constant/polyMesh
// for the mesh, 0/ for initial fields, one folder per written time, postProcessing/ for
// function-object output.
#include <filesystem>
#include <string>
#include <vector>

#include "io/AtomicFile.hpp"

namespace dfdrl {

class CaseDirectory {
public:
    explicit CaseDirectory(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system(const std::string& file) const { return root_ / "system" / file; }
    std::filesystem::path constant(const std::string& file) const { return root_ / "constant" / file; }
    std::filesystem::path polyMesh() const { return root_ / "constant" / "polyMesh"; }
    std::filesystem::path timeDir(double time) const { return root_ / timeName(time); }
    std::filesystem::path postProcessing(const std::string& function, double startTime) const;

    /// Time folders present (names that parse as numbers, sorted by value).
    std::vector<double> times() const;
    double latestTime() const; // throws IOError if there is none

    /// OpenFOAM's time folder name: general format with `precision` significant digits.
    static std::string timeName(double time, int precision = 8);

private:
    std::filesystem::path root_;
};

} // namespace dfdrl
