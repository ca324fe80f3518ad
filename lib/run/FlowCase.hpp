#pragma once
// A flow case read from its folder: settings (system/controlDict, fvSchemes, fvSolution,
// constant/transportProperties — YAML), the mesh (constant/polyMesh), the fields of the start
// time, and the function objects.  The application's time loop and the RL environment both
// drive it through advance().  It owns the case's Time (io/Time.hpp): the solver steps it, the
// time loop reads its schedule.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "io/CaseDirectory.hpp"
#include "postProcessing/ForceCoeffs.hpp"
#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl {

/// How a FlowCase is opened when not as controlDict says (the RL environment's way).
struct FlowCaseOptions {
    std::optional<double> startTime{}; // instead of controlDict's startFrom/startTime
    bool functionObjects = true;       // false: none run and none writes (controlDict's forceCoeffs
                                       // settings are still read, for forceSettings())
    bool requireOwnPlant = false;      // the start folder must hold a state of this case's ν and
                                       // inlet (run/PlantRecord.hpp): an InputError otherwise
    std::optional<std::filesystem::path>
        plantReference{}; // whose U defines the inlet (default: the
                          // case's earliest time folder; dfEval: the training case's)
};

class FlowCase {
public:
    explicit FlowCase(const std::filesystem::path& caseDir, const FlowCaseOptions& options = {});

    const CaseDirectory& caseDir() const { return case_; }
    const PolyMesh& mesh() const { return *mesh_; }
    IncompressibleFlow& flow() { return *flow_; }
    const IncompressibleFlow& flow() const { return *flow_; }
    const Time& time() const { return *time_; }
    /// The time the case started from (controlDict's startFrom, or FlowCaseOptions::startTime).
    double startTime() const { return startTime_; }

    /// One time step followed by the function objects.
    void advance();
    /// Writes the current time folder (U, p, phi and the old convection term), atomically.
    void writeTime() const;
    /// Runs to endTime (or, with stopAt steadyState, until the flow is steady), writing every writeInterval
    /// and the last time; prints progress. Returns the steps taken. `beforeStep` (if given) runs before every
    /// time step: where a controller sets the jets.
    long run(const std::function<void()>& beforeStep = {});

    /// Force coefficients of the forceCoeffs function object, one entry per step (empty if none).
    const std::vector<double>& timeHistory() const { return tHist_; }
    const std::vector<double>& cdHistory() const { return cdHist_; }
    const std::vector<double>& clHistory() const { return clHist_; }
    const ForceCoeffs* forceCoeffs() const { return forces_; }
    /// The first forceCoeffs function of controlDict: its name and settings (nullopt if none).
    const std::optional<std::pair<std::string, ForceCoeffsSettings>>& forceSettings() const {
        return forceSettings_;
    }
    /// The current flow as function objects and controllers see it (at `time`, default now).
    FlowView view() const { return view(time_->value()); }
    FlowView view(double time) const;
    /// The settings as resolved, for the banner.
    std::vector<std::string> describe() const;

private:
    void executeFunctionObjects();
    // Once per run: a warning when explicit convection's Courant number passes where it diverges.
    void warnAboutExplicitCourant();

    CaseDirectory case_;
    std::unique_ptr<Time> time_; // before flow_, which refers to it
    std::unique_ptr<PolyMesh> mesh_;
    std::unique_ptr<IncompressibleFlow> flow_;
    std::vector<std::unique_ptr<FunctionObject>> functions_;
    ForceCoeffs* forces_ = nullptr;
    std::optional<std::pair<std::string, ForceCoeffsSettings>> forceSettings_;
    double startTime_ = 0.0;
    std::vector<double> tHist_, cdHist_, clHist_;
    bool courantWarned_ = false;
};

} // namespace dfdrl
