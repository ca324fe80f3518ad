// A decaying shear wave carried through a channel: an exact unsteady Navier–Stokes solution
//     u = U0 + A sin(π y / H) exp(−ν π² t / H²),   v = 0,   p = 0
// (u·∇u = 0, so it is the heat equation across the channel).  Walls moving at U0, the exact
// profile at the inlet, zero-gradient velocity and fixed pressure at the outlet.  On triangular
// prisms the outlet cells' centres are off the face normals, so this checks the boundary
// treatment in time too: the error at t = 1 (Δt ∝ h, space and time together) must fall at
// second order between 32 × 16 and 64 × 32 cells.
#include <gtest/gtest.h>

#include <cmath>

#include "ChannelMesh.hpp"
#include "ExactSolution.hpp"
#include "finiteVolume/StandardConditions.hpp"

using namespace dfdrl;

namespace {

constexpr double U0 = 1.0, A = 0.5, H = 1.0, nu = 0.1;

test::VelocityField shearWave() {
    return [](const Vector& x, double t) {
        return Vector(U0 + A * std::sin(M_PI * x.y() / H) * std::exp(-nu * M_PI * M_PI * t / (H * H)), 0, 0);
    };
}

// Max |u − u_exact| over the cells at t = 1.
double shearWaveError(int ny, bool triangles, double distortion) {
    const test::VelocityField exact = shearWave();
    const PolyMesh mesh = buildBoxMesh(test::channelMesh(ny, distortion, triangles));
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    const Label left = mesh.findPatch("left"), right = mesh.findPatch("right");
    const Eigen::MatrixXd wallVelocity = Eigen::RowVector3d(U0, 0, 0);
    U.setCondition(left, std::make_unique<test::ExactVelocityCondition>(mesh, left, exact));
    U.setCondition(right, std::make_unique<ZeroGradientCondition>(mesh, right, 3));
    p.setCondition(left, std::make_unique<ZeroGradientCondition>(mesh, left, 1));
    p.setCondition(right, std::make_unique<FixedValueCondition>(mesh, right, Eigen::MatrixXd::Zero(1, 1)));
    for (const char* wall : {"bottom", "top"}) {
        const Label i = mesh.findPatch(wall);
        U.setCondition(i, std::make_unique<FixedValueCondition>(mesh, i, wallVelocity));
        p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    test::setExactVelocity(U, exact);
    IncompressibleFlowSettings settings;
    settings.nu = nu;
    Time time(0.1 / ny); // as in the Poiseuille test; ν Δt / h² = 0.01 ny, far from where prisms go unstable
    IncompressibleFlow flow(mesh, time, std::move(U), std::move(p), settings);
    flow.initialiseFluxes();
    for (int i = 0; i < 10 * ny; ++i)
        flow.advance();
    return test::maxVelocityError(flow, exact);
}

void expectSecondOrder(bool triangles, double distortion) {
    test::expectSecondOrder(shearWaveError(16, triangles, distortion),
                            shearWaveError(32, triangles, distortion), "at t = 1, 32 x 16 -> 64 x 32");
}

} // namespace

TEST(ShearWave, SecondOrderOnPrisms) {
    expectSecondOrder(true, 0.0);
}
TEST(ShearWave, SecondOrderOnDistortedHexes) {
    expectSecondOrder(false, 0.04);
}
