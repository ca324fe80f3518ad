// A decaying shear wave carried through a channel: an exact unsteady Navier–Stokes solution
//     u = U0 + A sin(π y / H) exp(−ν π² t / H²),   v = 0,   p = 0
// (u·∇u = 0, so it is the heat equation across the channel).  Walls moving at U0, the exact
// profile at the inlet, zero-gradient velocity and fixed pressure at the outlet.  On triangular
// prisms the outlet cells' centres are off the face normals, so this checks the boundary
// treatment in time too: the error at t = 1 (Δt ∝ h, space and time together) must fall at
// second order between 32 × 16 and 64 × 32 cells.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ChannelMesh.hpp"
#include "finiteVolume/StandardConditions.hpp"
#include "solvers/IncompressibleFlow.hpp"

using namespace dfdrl;

namespace {

struct ShearWave {
    double U0 = 1.0, A = 0.5, H = 1.0, nu = 0.1;
    Vector velocity(const Vector& x, double t) const {
        return Vector(U0 + A * std::sin(M_PI * x.y() / H) * std::exp(-nu * M_PI * M_PI * t / (H * H)), 0, 0);
    }
};

// The exact velocity on the inlet faces at the time the solver asks for.
class ShearWaveInlet : public BoundaryCondition {
public:
    ShearWaveInlet(const PolyMesh& mesh, Label patch, const ShearWave& wave)
        : BoundaryCondition(mesh, patch, 3), wave_(wave) {
        weight_.setOnes();
        update(0.0);
    }
    std::string type() const override { return "shearWaveInlet"; }
    void update(double time) override {
        for (Label i = 0; i < size(); ++i)
            ref_.row(i) = wave_.velocity(mesh().faceCentres()[patch().start + i], time).transpose();
    }

private:
    ShearWave wave_;
};

// Max |u − u_exact| over the cells at t = 1.
double shearWaveError(int ny, bool triangles, double distortion) {
    const ShearWave wave;
    const PolyMesh mesh = buildBoxMesh(test::channelMesh(ny, distortion, triangles));
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    const Label left = mesh.findPatch("left"), right = mesh.findPatch("right");
    const Eigen::MatrixXd wallVelocity = Eigen::RowVector3d(wave.U0, 0, 0);
    U.setCondition(left, std::make_unique<ShearWaveInlet>(mesh, left, wave));
    U.setCondition(right, std::make_unique<ZeroGradientCondition>(mesh, right, 3));
    p.setCondition(left, std::make_unique<ZeroGradientCondition>(mesh, left, 1));
    p.setCondition(right, std::make_unique<FixedValueCondition>(mesh, right, Eigen::MatrixXd::Zero(1, 1)));
    for (const char* wall : {"bottom", "top"}) {
        const Label i = mesh.findPatch(wall);
        U.setCondition(i, std::make_unique<FixedValueCondition>(mesh, i, wallVelocity));
        p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    for (Label c = 0; c < mesh.nCells(); ++c)
        U.cells().row(c) = wave.velocity(mesh.cellCentres()[c], 0.0).transpose();
    IncompressibleFlowSettings settings;
    settings.nu = wave.nu;
    settings.deltaT = 0.1 / ny; // as in the Poiseuille test; ν Δt / h² = 0.01 ny, far from where prisms go unstable
    IncompressibleFlow flow(mesh, std::move(U), std::move(p), settings);
    flow.initialiseFluxes();
    for (int i = 0; i < 10 * ny; ++i)
        flow.advance();
    double error = 0.0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vector u = flow.U().cells().row(c).transpose();
        error = std::max(error, (u - wave.velocity(mesh.cellCentres()[c], flow.time())).norm());
    }
    return error;
}

void expectSecondOrder(bool triangles, double distortion) {
    const double coarse = shearWaveError(16, triangles, distortion);
    const double fine = shearWaveError(32, triangles, distortion);
    const double order = std::log2(coarse / fine);
    std::printf("max velocity error at t = 1: %.4e (32 x 16) -> %.4e (64 x 32): order %.2f\n", coarse, fine, order);
    EXPECT_GT(order, 1.7) << "errors " << coarse << " -> " << fine;
}

} // namespace

TEST(ShearWave, SecondOrderOnPrisms) { expectSecondOrder(true, 0.0); }
TEST(ShearWave, SecondOrderOnDistortedHexes) { expectSecondOrder(false, 0.04); }
