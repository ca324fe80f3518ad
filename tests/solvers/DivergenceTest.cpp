// A diverging run stops with a DivergenceError that says when (time, step), where (cell and its
// centre) and what (the Courant number against maxCourant, or which field is not a number).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../ErrorMessage.hpp"
#include "ChannelMesh.hpp"

using namespace dfdrl;

namespace {

struct Channel {
    Channel(double Um, double deltaT) : time(deltaT), flow(test::channelFlow(mesh(), time, Um, 0.1)) {
        flow->initialiseFluxes();
    }
    static const PolyMesh& mesh() {
        static const PolyMesh m = buildBoxMesh(test::channelMesh(8, 0.0, false));
        return m;
    }
    Time time;
    std::unique_ptr<IncompressibleFlow> flow;
};

} // namespace

TEST(Divergence, CourantNumberAboveTheLimitStopsTheRun) {
    Channel channel(100.0, 0.01); // Courant number ≈ 100 · 0.01 · 8 = 8 > 5
    auto& flow = channel.flow;
    const std::string message = test::errorOf<DivergenceError>([&] { flow->advance(); });
    EXPECT_NE(message.find("time 0.01 (step 1)"), std::string::npos) << message;
    EXPECT_NE(message.find("exceeds maxCourant 5"), std::string::npos) << message;
    EXPECT_NE(message.find(" in cell "), std::string::npos) << message;
}

TEST(Divergence, NotANumberNamesTheFieldAndACell) {
    Channel channel(1.0, 0.01);
    auto& flow = channel.flow;
    flow->advance();
    flow->U().cells()(37, 0) = std::numeric_limits<double>::quiet_NaN();
    const std::string message = test::errorOf<DivergenceError>([&] { flow->advance(); });
    EXPECT_NE(message.find("(step 2)"), std::string::npos) << message;
    // (the implicit solves spread it to every cell within the step: the first one is named)
    EXPECT_NE(message.find("U is not a number in cell "), std::string::npos) << message;
}

TEST(Divergence, AStableRunReportsItsCourantNumber) {
    Channel channel(1.0, 0.01);
    auto& flow = channel.flow;
    const StepReport& report = flow->advance();
    EXPECT_GT(report.courantMax, 0.01);
    EXPECT_LT(report.courantMax, 1.0);
    EXPECT_LT(report.continuityError, 1e-13);
}
