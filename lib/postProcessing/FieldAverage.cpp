#include "postProcessing/FieldAverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Log.hpp"
#include "finiteVolume/FieldIO.hpp"
#include "io/AtomicFile.hpp"

namespace dfdrl {

namespace {

const std::vector<std::string> averagedFields{"U", "p"};

const VolField& fieldOf(const FlowView& flow, const std::string& name) {
    return name == "U" ? flow.U : flow.p;
}

} // namespace

std::filesystem::path FieldAverage::stateFile() const {
    return std::filesystem::path("uniform") / "functionObjects" / name();
}

FieldAverage::FieldAverage(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
    : FunctionObject(name), mesh_(ctx.mesh),
      timeStart_(d.getOr<double>("timeStart", -std::numeric_limits<double>::infinity())),
      lastTime_(ctx.startTime) {
    const auto fields = d.get<std::vector<std::string>>("fields");
    if (fields.empty())
        throw d.error("fields", "names no field; valid choices are: U, p");
    const bool restartOnRestart = d.getOr<bool>("restartOnRestart", false);
    const std::filesystem::path state = ctx.startTimeDir / stateFile();
    const std::optional<Dictionary> stored =
        !restartOnRestart && std::filesystem::exists(state)
            ? std::optional<Dictionary>(Dictionary::readFile(state).subDict("totalTime"))
            : std::nullopt;
    const Label nBoundary = mesh_.nFaces() - mesh_.nInternalFaces();
    for (const Patch& patch : mesh_.patches())
        if (patch.type != "empty")
            averagedRows_.emplace_back(patch.start - mesh_.nInternalFaces(), patch.size);
    for (const std::string& f : fields) {
        if (std::find(averagedFields.begin(), averagedFields.end(), f) == averagedFields.end())
            throw d.error("fields", fmt::format("unknown field '{}'; valid choices are: U, p", f));
        for (const Mean& m : means_)
            if (m.field == f)
                throw d.error("fields", fmt::format("'{}' is named twice", f));
        const int nc = f == "U" ? 3 : 1;
        Mean m{f, Eigen::MatrixXd::Zero(mesh_.nCells(), nc), Eigen::MatrixXd::Zero(nBoundary, nc), 0.0,
               f == "U" ? velocityDimensions : kinematicPressureDimensions};
        // A restart continues the averages the start time holds; a field it lacks starts afresh.
        if (stored && stored->has(f)) {
            const std::filesystem::path file = ctx.startTimeDir / (f + "Mean");
            if (!std::filesystem::exists(file))
                throw IOError(fmt::format("{} records a mean of {} but {} is missing", state.string(), f,
                                          file.string()));
            CellAndBoundaryValues v = readCellFieldWithBoundary(file, f + "Mean", mesh_, nc, m.dimensions);
            m.cells = std::move(v.cells);
            m.boundary = std::move(v.boundary);
            m.totalTime = stored->getInRange(f, 0.0, std::numeric_limits<double>::max());
        } else if (stored) {
            log::warning("{}: {} holds no mean of {}; it is averaged from time {:g} on", name, state.string(),
                         f, ctx.startTime);
        }
        means_.push_back(std::move(m));
    }
}

void FieldAverage::execute(const FlowView& flow) {
    const double dt = flow.time - lastTime_;
    lastTime_ = flow.time;
    // The initial state closes no step (dt = 0); steps that end before timeStart are not averaged.
    if (!(dt > 0.0) || flow.time < timeStart_ - 1e-12 * std::max(1.0, std::abs(timeStart_)))
        return;
    for (Mean& m : means_) {
        const VolField& x = fieldOf(flow, m.field);
        m.totalTime += dt;
        const double w = dt / m.totalTime;
        m.cells += w * (x.cells() - m.cells);
        for (const auto& [row, size] : averagedRows_) // empty patches carry no values
            m.boundary.middleRows(row, size) +=
                w * (x.boundary().middleRows(row, size) - m.boundary.middleRows(row, size));
    }
}

void FieldAverage::write(const std::filesystem::path& timeDir, const std::string& timeName) const {
    std::string state = fmt::format(
        "# fieldAverage {}: the time each mean of this folder averages over\ntotalTime:\n", name());
    bool any = false;
    for (const Mean& m : means_) {
        if (m.totalTime == 0.0) // nothing averaged yet (before timeStart): a restart starts afresh
            continue;
        writeCellField(mesh_, m.field + "Mean", m.cells, m.dimensions, timeDir / (m.field + "Mean"), timeName,
                       &m.boundary);
        state += fmt::format("  {}: {}\n", m.field,
                             m.totalTime); // shortest exact form: restarts continue bit for bit
        any = true;
    }
    if (any)
        writeFileAtomically(timeDir / stateFile(), state);
}

void FieldAverage::removeFrom(const std::filesystem::path& timeDir) {
    namespace fs = std::filesystem;
    fs::remove_all(timeDir / "uniform" / "functionObjects");
    if (fs::is_directory(timeDir / "uniform") && fs::is_empty(timeDir / "uniform"))
        fs::remove(timeDir / "uniform");
    for (const std::string& f : averagedFields)
        fs::remove(timeDir / (f + "Mean"));
}

} // namespace dfdrl
