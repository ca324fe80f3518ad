#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ChannelMesh.hpp"
#include "finiteVolume/StandardConditions.hpp"
#include "finiteVolume/TimeFunction.hpp"
#include "solvers/IncompressibleFlow.hpp"

using namespace dfdrl;

namespace {

// Channel of length 2H, walls top and bottom, parabolic inlet, fixed-pressure outlet.
struct Channel {
    PolyMesh mesh;
    explicit Channel(const BoxMeshSettings& s) : mesh(buildBoxMesh(s)) {}
};

struct ChannelResult {
    double velocityError; // max over the developed half
    double pressureGradient;
    double continuityError;
};

ChannelResult runChannel(int ny, double distortion, bool triangles) {
    const Channel ch(test::channelMesh(ny, distortion, triangles));
    const double Um = 1.0, nu = 0.1, H = 1.0;
    Time time(0.1 / ny);
    auto flow = test::channelFlow(ch.mesh, time, Um, nu);
    for (int i = 0; i < 200 * ny; ++i) // t = 20: the slowest mode has decayed by e^-20
        flow->advance();
    ChannelResult r{0.0, 0.0, flow->lastStep().continuityError};
    for (Label c = 0; c < ch.mesh.nCells(); ++c) {
        const Vector& x = ch.mesh.cellCentres()[c];
        if (x.x() < 1.0)
            continue;
        const double exact = 4 * Um * x.y() * (H - x.y()) / (H * H);
        const double e = std::abs(flow->U().cells()(c, 0) - exact);
        r.velocityError = std::max(r.velocityError, e);
    }
    const Label c1 = ch.mesh.findCell(Vector(1.1, 0.5, 0.05)), c2 = ch.mesh.findCell(Vector(1.9, 0.5, 0.05));
    r.pressureGradient = (flow->p().cells()(c2, 0) - flow->p().cells()(c1, 0)) /
                         (ch.mesh.cellCentres()[c2].x() - ch.mesh.cellCentres()[c1].x());
    return r;
}

void expectSecondOrder(double distortion, bool triangles) {
    const ChannelResult coarse = runChannel(16, distortion, triangles);
    const ChannelResult fine = runChannel(32, distortion, triangles);
    const double order = std::log2(coarse.velocityError / fine.velocityError);
    std::printf("max velocity error %.4e (32 x 16) -> %.4e (64 x 32): order %.2f\n", coarse.velocityError,
                fine.velocityError, order);
    EXPECT_GT(order, 1.7) << "errors " << coarse.velocityError << " -> " << fine.velocityError;
    const double dpdx = -8 * 0.1 * 1.0; // −8 ν Um / H²
    EXPECT_NEAR(fine.pressureGradient, dpdx, 0.03 * std::abs(dpdx));
    EXPECT_LT(fine.continuityError, 1e-10);
}

} // namespace

TEST(Poiseuille, SecondOrderOnUniformHexes) {
    expectSecondOrder(0.0, false);
}
TEST(Poiseuille, SecondOrderOnDistortedHexes) {
    expectSecondOrder(0.04, false);
}
// Quads split into two triangular prisms: boundary-cell centres sit h/6 off the face normals.
TEST(Poiseuille, SecondOrderOnPrisms) {
    expectSecondOrder(0.0, true);
}

// An inflow that ramps in time (a table of Um): at every step the inlet's face values are the
// table's Um at the new time times the parabola, and the flow through the channel follows it.
TEST(TimeVaryingInlet, InletFacesFollowTheTableEveryStep) {
    const PolyMesh mesh = buildBoxMesh(test::channelMesh(8, 0.0, false));
    Time time(0.01);
    auto flow = test::channelFlow(mesh, time, 1.0, 0.1);
    const Label left = mesh.findPatch("left");
    const foam::Dict d = foam::Dict::parse("Um table ((0 0.5) (0.1 1.5) (1 1.5));", "0/U");
    flow->U().setCondition(
        left, std::make_unique<ParabolicInletCondition>(mesh, left, readTimeFunction(d, "Um", 1)));
    const ParabolicInletCondition unit(mesh, left, 1.0);
    flow->U().updateBoundary(0.0);
    flow->initialiseFluxes();
    const Label first = mesh.patches()[left].start - mesh.nInternalFaces();
    for (int step = 1; step <= 15; ++step) {
        flow->advance();
        const double t = time.value(), Um = t < 0.1 ? 0.5 + 10.0 * t : 1.5;
        const Eigen::MatrixXd faces = flow->U().boundary().middleRows(first, unit.size());
        EXPECT_LT((faces - Um * unit.refValue()).cwiseAbs().maxCoeff(), 1e-14) << "step " << step;
        double inflow = 0.0, unitInflow = 0.0; // the flux through the inlet is Um times the unit profile's
        for (Label f = mesh.patches()[left].start; f < mesh.patches()[left].end(); ++f) {
            inflow -= flow->phi()[f];
            unitInflow -=
                unit.refValue().row(f - mesh.patches()[left].start).dot(mesh.faceAreas()[f].transpose());
        }
        EXPECT_NEAR(inflow, Um * unitInflow, 1e-14) << "step " << step;
    }
}
