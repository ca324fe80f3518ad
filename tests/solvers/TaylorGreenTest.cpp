// The Taylor–Green vortex in the closed box [−½, ½]², an exact unsteady Navier–Stokes solution
//     u = −cos(πx) sin(πy) F(t),   v = sin(πx) cos(πy) F(t),   p = −(cos 2πx + cos 2πy) F(t)² / 4,
// F(t) = exp(−2π²νt): convection and the pressure gradient balance, and the vortex decays by
// viscosity.  The walls carry the exact (tangential) velocity; the pressure's normal derivative
// is zero on them, and no boundary fixes its level (a reference cell does).  The error at t = 0.5
// (Δt ∝ h, space and time together) must fall at second order between 16² and 32² cells, on
// uniform and distorted hexahedra.  (Not yet on triangular prisms: there the error is first
// order and grows as Δt shrinks; docs/validation.md.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "finiteVolume/StandardConditions.hpp"
#include "mesh/BoxMesh.hpp"
#include "solvers/IncompressibleFlow.hpp"

using namespace dfdrl;

namespace {

struct TaylorGreen {
    double nu = 0.01;
    double decay(double t) const { return std::exp(-2.0 * M_PI * M_PI * nu * t); }
    Vector velocity(const Vector& x, double t) const {
        const double F = decay(t);
        return Vector(-std::cos(M_PI * x.x()) * std::sin(M_PI * x.y()) * F,
                      std::sin(M_PI * x.x()) * std::cos(M_PI * x.y()) * F, 0.0);
    }
};

// The exact velocity on the walls at the time the solver asks for.
class TaylorGreenWall : public BoundaryCondition {
public:
    TaylorGreenWall(const PolyMesh& mesh, Label patch, const TaylorGreen& vortex)
        : BoundaryCondition(mesh, patch, 3), vortex_(vortex) {
        weight_.setOnes();
        update(0.0);
    }
    std::string type() const override { return "taylorGreenWall"; }
    void update(double time) override {
        for (Label i = 0; i < size(); ++i)
            ref_.row(i) = vortex_.velocity(mesh().faceCentres()[patch().start + i], time).transpose();
    }

private:
    TaylorGreen vortex_;
};

// Max |u − u_exact| over the cells at t = 0.5.
double taylorGreenError(int n, bool triangles, double distortion) {
    const TaylorGreen vortex;
    BoxMeshSettings s;
    s.min = Vector(-0.5, -0.5, 0.0);
    s.max = Vector(0.5, 0.5, 0.1);
    s.nx = s.ny = n;
    s.distortion = distortion;
    s.triangles = triangles;
    const PolyMesh mesh = buildBoxMesh(s);
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    for (const char* wall : {"left", "right", "bottom", "top"}) {
        const Label i = mesh.findPatch(wall);
        U.setCondition(i, std::make_unique<TaylorGreenWall>(mesh, i, vortex));
        p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    for (Label c = 0; c < mesh.nCells(); ++c)
        U.cells().row(c) = vortex.velocity(mesh.cellCentres()[c], 0.0).transpose();
    IncompressibleFlowSettings settings;
    settings.nu = vortex.nu;
    settings.deltaT = 0.2 / n; // Courant number ≈ 0.2
    IncompressibleFlow flow(mesh, std::move(U), std::move(p), settings);
    flow.initialiseFluxes();
    const int steps = static_cast<int>(std::lround(0.5 / settings.deltaT));
    for (int i = 0; i < steps; ++i)
        flow.advance();
    double error = 0.0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vector u = flow.U().cells().row(c).transpose();
        error = std::max(error, (u - vortex.velocity(mesh.cellCentres()[c], flow.time())).norm());
    }
    return error;
}

void expectSecondOrder(bool triangles, double distortion) {
    const double coarse = taylorGreenError(16, triangles, distortion);
    const double fine = taylorGreenError(32, triangles, distortion);
    const double order = std::log2(coarse / fine);
    std::printf("max velocity error at t = 0.5: %.4e (16 x 16) -> %.4e (32 x 32): order %.2f\n", coarse, fine, order);
    EXPECT_GT(order, 1.7) << "errors " << coarse << " -> " << fine;
}

} // namespace

TEST(TaylorGreen, SecondOrderOnUniformHexes) { expectSecondOrder(false, 0.0); }
TEST(TaylorGreen, SecondOrderOnDistortedHexes) { expectSecondOrder(false, 0.04); }
