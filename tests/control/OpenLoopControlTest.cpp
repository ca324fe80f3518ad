// cylinderFoamDRL with open-loop jet control, from the developed coarse flow.
#include <gtest/gtest.h>

#include "PlantCase.hpp"
#include "postProcessing/ForceHistory.hpp"

using namespace dfdrl;
using namespace dfdrl::test;
namespace fs = std::filesystem;

namespace {

struct Means {
    double cd = 0, cl = 0, qstar = 0;
};

Means runFromDeveloped(const std::string& name, const std::string& controller) {
    const fs::path dir = copyOfDevelopedCase(name);
    substituteInFile(dir / "system/controlDict", "endTime: 4", "endTime: 5.5");
    substituteInFile(dir / "constant/controlProperties", "  type: none[^\n]*", controller);
    const RunResult r = run((binDir / "cylinderFoamDRL").string() + " -case " + dir.string());
    EXPECT_EQ(r.status, 0) << r.output;
    const ForceHistory h =
        ForceHistory::readFile(dir / "postProcessing/forceCoeffs/4/coefficient.dat").window(4.5, 5.5);
    Means m;
    for (std::size_t i = 0; i < h.size(); ++i) {
        m.cd += h.column("Cd")[i] / h.size();
        m.cl += h.column("Cl")[i] / h.size();
        m.qstar += h.column("Qstar_jet1")[i] / h.size();
    }
    EXPECT_NEAR(h.column("Qstar_jet1").back(), -h.column("Qstar_jet2").back(), 1e-15);
    return m;
}

} // namespace

// Blowing at the top and sucking at the bottom acts like an anticlockwise rotation of the
// cylinder (the suction keeps the lower boundary layer attached): the wake turns upwards, the
// lift goes negative and the drag drops (for rotating cylinders at Re 100 the mean drag falls
// with the rotation rate).
TEST(OpenLoopControl, ConstantJetLowersDragAndPullsLiftDown) {
    const Means none = runFromDeveloped("none", "  type: none");
    const Means jet = runFromDeveloped("constant", "  type: constant\n  amplitude: 1.5");
    EXPECT_EQ(none.qstar, 0.0);
    EXPECT_NEAR(jet.qstar, 0.0582 * 1.5, 2e-4);
    EXPECT_LT(jet.cd, none.cd - 0.03) << "uncontrolled " << none.cd << ", jets " << jet.cd;
    EXPECT_LT(jet.cl, -1.0);
    EXPECT_LT(std::abs(none.cl), 0.2);
}
