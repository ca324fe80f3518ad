#pragma once
// Post-processing run alongside the solver, configured in controlDict's `functions`
// (OpenFOAM's function objects): execute() after every time step, results written to
// postProcessing/<name>/<startTime>/<file>.dat with commented headers whose last comment line
// names the columns.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/Registry.hpp"
#include "fields/VolField.hpp"
#include "io/Dictionary.hpp"

namespace dfdrl {

/// What a function object may look at: the current flow, read-only.
struct FlowView {
    const PolyMesh& mesh;
    const VolField& U;
    const VolField& p;
    double time;
    double nu;
};

class FunctionObject {
public:
    explicit FunctionObject(std::string name) : name_(std::move(name)) {}
    virtual ~FunctionObject() = default;
    const std::string& name() const { return name_; }
    /// Called after each time step (and once for the initial state).
    virtual void execute(const FlowView& flow) = 0;
    /// Adds what the function keeps across restarts to the time folder being written (timeDir,
    /// named timeName); most keep nothing.
    virtual void write(const std::filesystem::path& timeDir, const std::string& timeName) const {}

private:
    std::string name_;
};

/// A .dat file under postProcessing/: header lines, then one row per execute(). The file is made
/// with its first row, so that a run with nothing to do (already at endTime) leaves no empty one.
/// A row that cannot be written (a full disk) is an IOError naming the file.
class DatFile {
public:
    DatFile(const std::filesystem::path& file, const std::vector<std::string>& headerLines,
            const std::vector<std::string>& columns);
    void writeRow(double time, const std::vector<double>& values);
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::string header_;
    std::ofstream out_;
};

struct FunctionObjectContext {
    std::filesystem::path outputDir; // postProcessing/<name>/<startTime>
    const PolyMesh& mesh;
    std::filesystem::path caseDir; // for settings under constant/
    const VolField* U = nullptr;   // the velocity, whose conditions (e.g. jets) a function may report on
    std::filesystem::path startTimeDir{}; // the time folder the run starts from (what write() left there)
    double startTime = 0.0;
};

/// A function object's name names its output folder (postProcessing/<name>), so it must be a word:
/// letters, digits, `_`, `-` and `.`, starting with a letter, a digit or `_` (no `/`, no `..`).
/// Otherwise an InputError at the entry `name` of `functions` (file:line:key).
void checkFunctionObjectName(const Dictionary& functions, const std::string& name);

using FunctionObjectRegistry =
    Registry<FunctionObject, const std::string&, const Dictionary&, const FunctionObjectContext&>;
FunctionObjectRegistry& functionObjects();
/// forceCoeffs, probes, sensors, fieldAverage.
void registerStandardFunctionObjects(FunctionObjectRegistry& registry);

} // namespace dfdrl
