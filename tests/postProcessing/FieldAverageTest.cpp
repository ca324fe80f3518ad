// The fieldAverage function object (postProcessing/FieldAverage.hpp): time-weighted means of U and p
// on cells and boundary faces, from timeStart on, continued bit for bit from what it writes into a
// time folder, and bad settings named by file, line and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../ErrorMessage.hpp"
#include "FieldTestSupport.hpp"
#include "postProcessing/FieldAverage.hpp"

using namespace dfdrl;
using dfdrl::test::coarseCylinderMesh;
using dfdrl::test::sampledField;
namespace fs = std::filesystem;

namespace {

// Fields that change with time in a way no two steps share: U = (1 + t x, t² y, 0), p = sin(3t) + x.
VolField velocityAt(double t) {
    return sampledField(coarseCylinderMesh(), "U", 3, [t](const Vector& x) {
        Eigen::RowVectorXd v(3);
        v << 1.0 + t * x.x(), t * t * x.y(), 0.0;
        return v;
    });
}
VolField pressureAt(double t) {
    return sampledField(coarseCylinderMesh(), "p", 1, [t](const Vector& x) {
        return Eigen::RowVectorXd::Constant(1, std::sin(3.0 * t) + x.x());
    });
}

const std::vector<double> times{0.0, 0.1, 0.25, 0.3, 0.6, 0.65, 1.0}; // unequal steps

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("dfdrl_fieldAverage_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

Dictionary settings(const std::string& yaml) {
    return Dictionary::fromString(yaml, "controlDict");
}

FieldAverage make(const std::string& yaml, const fs::path& startDir = {}, double startTime = 0.0) {
    // fieldAverage writes nothing under postProcessing/, only into time folders
    const FunctionObjectContext ctx{
        fs::temp_directory_path() / "unused", coarseCylinderMesh(), {}, nullptr, startDir, startTime};
    return FieldAverage("fieldAverage1", settings(yaml), ctx);
}

void step(FieldAverage& f, double t) {
    const VolField U = velocityAt(t), p = pressureAt(t);
    f.execute(FlowView{coarseCylinderMesh(), U, p, t, 1e-3});
}

} // namespace

TEST(FieldAverage, MeansAreWeightedByTheStepsOnCellsAndBoundaryFaces) {
    FieldAverage f = make("fields: [U, p]\n");
    for (double t : times)
        step(f, t);
    // Σ Δt_k x(t_k) / Σ Δt_k over the steps (the initial state closes none)
    Eigen::MatrixXd Uc = Eigen::MatrixXd::Zero(coarseCylinderMesh().nCells(), 3), Ub, pc, pb;
    Ub = Eigen::MatrixXd::Zero(velocityAt(0).boundary().rows(), 3);
    pc = Eigen::MatrixXd::Zero(Uc.rows(), 1);
    pb = Eigen::MatrixXd::Zero(Ub.rows(), 1);
    std::vector<std::pair<Label, Label>> emptyRows;
    for (const Patch& patch : coarseCylinderMesh().patches()) // empty patches carry no values
        if (patch.type == "empty")
            emptyRows.emplace_back(patch.start - coarseCylinderMesh().nInternalFaces(), patch.size);
    for (std::size_t k = 1; k < times.size(); ++k) {
        const double dt = times[k] - times[k - 1];
        Uc += dt * velocityAt(times[k]).cells();
        Ub += dt * velocityAt(times[k]).boundary();
        pc += dt * pressureAt(times[k]).cells();
        pb += dt * pressureAt(times[k]).boundary();
    }
    for (const auto& [row, size] : emptyRows) {
        Ub.middleRows(row, size).setZero();
        pb.middleRows(row, size).setZero();
    }
    ASSERT_EQ(f.means().size(), 2u);
    EXPECT_EQ(f.means()[0].field, "U");
    EXPECT_DOUBLE_EQ(f.means()[0].totalTime, 1.0);
    EXPECT_LT((f.means()[0].cells - Uc).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((f.means()[0].boundary - Ub).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((f.means()[1].cells - pc).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((f.means()[1].boundary - pb).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FieldAverage, StepsEndingBeforeTimeStartAreLeftOut) {
    FieldAverage f = make("fields: [p]\ntimeStart: 0.3\n");
    for (double t : times)
        step(f, t);
    Eigen::MatrixXd pc = Eigen::MatrixXd::Zero(coarseCylinderMesh().nCells(), 1);
    double T = 0.0;
    for (std::size_t k = 1; k < times.size(); ++k)
        if (times[k] >= 0.3) {
            const double dt = times[k] - times[k - 1];
            pc += dt * pressureAt(times[k]).cells();
            T += dt;
        }
    EXPECT_DOUBLE_EQ(f.means()[0].totalTime, T);
    EXPECT_LT((f.means()[0].cells - pc / T).cwiseAbs().maxCoeff(), 1e-14);
}

// Written into a time folder and read back by a restarted run, the means continue bit for bit.
TEST(FieldAverage, ARestartFromAWrittenTimeContinuesBitForBit) {
    FieldAverage straight = make("fields: [U, p]\n");
    for (double t : times)
        step(straight, t);

    const fs::path timeDir = scratch("restart") / "0.3";
    FieldAverage first = make("fields: [U, p]\n");
    for (double t : {0.0, 0.1, 0.25, 0.3})
        step(first, t);
    first.write(timeDir, "0.3");
    EXPECT_TRUE(fs::exists(timeDir / "UMean"));
    EXPECT_TRUE(fs::exists(timeDir / "pMean"));
    EXPECT_TRUE(fs::exists(timeDir / "uniform/functionObjects/fieldAverage1"));

    FieldAverage resumed = make("fields: [U, p]\n", timeDir, 0.3);
    for (double t : {0.6, 0.65, 1.0})
        step(resumed, t);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(resumed.means()[k].totalTime, straight.means()[k].totalTime);
        EXPECT_TRUE(resumed.means()[k].cells == straight.means()[k].cells) << resumed.means()[k].field;
        EXPECT_TRUE(resumed.means()[k].boundary == straight.means()[k].boundary) << resumed.means()[k].field;
    }

    // restartOnRestart: the stored means are not used
    FieldAverage fresh = make("fields: [U, p]\nrestartOnRestart: true\n", timeDir, 0.3);
    step(fresh, 0.6);
    EXPECT_DOUBLE_EQ(fresh.means()[0].totalTime, 0.3);
    EXPECT_LT((fresh.means()[0].cells - velocityAt(0.6).cells()).cwiseAbs().maxCoeff(), 1e-15);

    // a field the stored folder lacks starts afresh, the others continue
    fs::remove(timeDir / "uniform/functionObjects/fieldAverage1");
    std::ofstream(timeDir / "uniform/functionObjects/fieldAverage1") << "totalTime:\n  p: 0.3\n";
    FieldAverage partly = make("fields: [U, p]\n", timeDir, 0.3);
    EXPECT_EQ(partly.means()[0].totalTime, 0.0);
    EXPECT_EQ(partly.means()[1].totalTime, 0.3);
    fs::remove_all(timeDir.parent_path());
}

TEST(FieldAverage, NothingAveragedYetWritesNothing) {
    FieldAverage f = make("fields: [U]\ntimeStart: 5\n");
    for (double t : times)
        step(f, t);
    const fs::path timeDir = scratch("early") / "1";
    f.write(timeDir, "1");
    EXPECT_FALSE(fs::exists(timeDir / "UMean"));
    EXPECT_FALSE(fs::exists(timeDir / "uniform"));
    fs::remove_all(timeDir.parent_path());
}

TEST(FieldAverage, BadFieldsAreNamedByFileLineAndKey) {
    EXPECT_EQ(test::errorOf([] { make("fields: [U, T]\n"); }),
              "controlDict:1:fields: unknown field 'T'; valid choices are: U, p");
    EXPECT_EQ(test::errorOf([] { make("fields: [p, p]\n"); }), "controlDict:1:fields: 'p' is named twice");
    EXPECT_EQ(test::errorOf([] { make("fields: []\n"); }),
              "controlDict:1:fields: names no field; valid choices are: U, p");
}
