#pragma once
// Time averages of the flow's fields (OpenFOAM's fieldAverage, its `mean` part):
//
//   fieldAverage:
//     type: fieldAverage
//     fields: [U, p]            # any of U, p
//     timeStart: 200            # optional: average the steps that end at or after this time
//     restartOnRestart: false   # optional: true starts the averages afresh when a run restarts
//
// Every step adds the field at its end, weighted by the step's length (the rectangle rule, as
// OpenFOAM does):  T ← T + Δt,  mean ← mean + (Δt / T)(x − mean),  on the cells and on the boundary
// faces, so that the mean's boundary values (inflow, walls, jets) are averages too and the mean
// vorticity follows from UMean by the operator that gives the instantaneous one (dfPlot vorticity
// -mean).  Each written time folder gets <field>Mean (calculated patches holding the mean face values)
// and uniform/functionObjects/<name> (YAML: the averaging time of each field); a run restarted
// from that folder continues the averages bit for bit.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "postProcessing/FunctionObject.hpp"

namespace dfdrl {

class FieldAverage : public FunctionObject {
public:
    FieldAverage(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx);
    void execute(const FlowView& flow) override;
    void write(const std::filesystem::path& timeDir, const std::string& timeName) const override;
    /// Removes from timeDir what any fieldAverage wrote there (<field>Mean and the state), so that a
    /// run started from a copy of it averages afresh (dfEval's controlled run).
    static void removeFrom(const std::filesystem::path& timeDir);

    struct Mean {
        std::string field;               // U or p
        Eigen::MatrixXd cells, boundary; // as VolField's cells() and boundary()
        double totalTime = 0.0;          // the time averaged over so far
        foam::Dimensions dimensions;
    };
    const std::vector<Mean>& means() const { return means_; }

private:
    /// Where the averages of the start time are kept, relative to a time folder.
    std::filesystem::path stateFile() const;

    const PolyMesh& mesh_;
    std::vector<Mean> means_;
    std::vector<std::pair<Label, Label>> averagedRows_; // (first row, rows) of each non-empty patch
    double timeStart_;
    double lastTime_; // the end of the last step seen: the next step's length is its time minus this
};

} // namespace dfdrl
