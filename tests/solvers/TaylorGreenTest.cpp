// The Taylor–Green vortex in the closed box [−½, ½]², an exact unsteady Navier–Stokes solution
//     u = −cos(πx) sin(πy) F(t),   v = sin(πx) cos(πy) F(t),   p = −(cos 2πx + cos 2πy) F(t)² / 4,
// F(t) = exp(−2π²νt): convection and the pressure gradient balance, and the vortex decays by
// viscosity.  The walls carry the exact (tangential) velocity; the pressure's normal derivative
// is zero on them, and no boundary fixes its level (a reference cell does).  The error at t = 0.5
// (Δt ∝ h, space and time together) must fall at second order between 16² and 32² cells, on
// uniform and distorted hexahedra, and on triangular prisms with the quadratic face velocity (with a
// non-orthogonal corrector too on the finer prisms: docs/validation.md); and in time alone at a fixed
// mesh, on all three.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ExactSolution.hpp"
#include "finiteVolume/StandardConditions.hpp"
#include "mesh/BoxMesh.hpp"

using namespace dfdrl;

namespace {

constexpr double nu = 0.01;

test::VelocityField taylorGreen() {
    return [](const Vector& x, double t) {
        const double F = std::exp(-2.0 * M_PI * M_PI * nu * t);
        return Vector(-std::cos(M_PI * x.x()) * std::sin(M_PI * x.y()) * F,
                      std::sin(M_PI * x.x()) * std::cos(M_PI * x.y()) * F, 0.0);
    };
}

// A flow and the Time it steps, both on the heap: the flow refers to the Time, and the pair moves.
struct FlowAndTime {
    std::unique_ptr<Time> time;
    std::unique_ptr<IncompressibleFlow> flow;
    IncompressibleFlow* operator->() const { return flow.get(); }
    IncompressibleFlow& operator*() const { return *flow; }
};

// The flow at t = 0.5 on n × n cells with Δt = 0.2 / (n · refine), with `settings` (ν set here).
FlowAndTime taylorGreenFlow(const PolyMesh& mesh, int n, int refine,
                            IncompressibleFlowSettings settings = {}) {
    const test::VelocityField exact = taylorGreen();
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    for (const char* wall : {"left", "right", "bottom", "top"}) {
        const Label i = mesh.findPatch(wall);
        U.setCondition(i, std::make_unique<test::ExactVelocityCondition>(mesh, i, exact));
        p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    test::setExactVelocity(U, exact);
    settings.nu = nu;
    auto time = std::make_unique<Time>(0.2 / (n * refine)); // Courant number ≈ 0.2 / refine
    auto flow = std::make_unique<IncompressibleFlow>(mesh, *time, std::move(U), std::move(p), settings);
    flow->initialiseFluxes();
    const int steps = static_cast<int>(std::lround(0.5 / time->deltaT()));
    for (int i = 0; i < steps; ++i)
        flow->advance();
    return {std::move(time), std::move(flow)};
}

IncompressibleFlowSettings withScheme(const std::string& convection) {
    IncompressibleFlowSettings s;
    s.convection = ConvectionScheme::parse(convection);
    return s;
}

IncompressibleFlowSettings withCorrectors(int nNonOrthogonalCorrectors) {
    IncompressibleFlowSettings s;
    s.nNonOrthogonalCorrectors = nNonOrthogonalCorrectors;
    return s;
}

IncompressibleFlowSettings withSmoothing(double rhieChowScale, const std::string& faceVelocity = "linear") {
    IncompressibleFlowSettings s;
    s.rhieChowScale = rhieChowScale;
    s.faceVelocity = faceVelocity;
    return s;
}

// Semi-implicit convection, its velocity matrix solved to a tight tolerance.
IncompressibleFlowSettings semiImplicit(IncompressibleFlowSettings s) {
    s.semiImplicitConvection = true;
    s.velocitySolver.solver = "biCGStab";
    s.velocitySolver.tolerance = 1e-12;
    return s;
}

PolyMesh box(int n, bool triangles, double distortion) {
    BoxMeshSettings s;
    s.min = Vector(-0.5, -0.5, 0.0);
    s.max = Vector(0.5, 0.5, 0.1);
    s.nx = s.ny = n;
    s.distortion = distortion;
    s.triangles = triangles;
    return buildBoxMesh(s);
}

// Max |u − u_exact| over the cells at t = 0.5.
double taylorGreenError(int n, bool triangles, double distortion,
                        const IncompressibleFlowSettings& settings = {}) {
    const PolyMesh mesh = box(n, triangles, distortion);
    return test::maxVelocityError(*taylorGreenFlow(mesh, n, 1, settings), taylorGreen());
}

// Temporal order at a fixed mesh: the velocity at t = 0.5 for Δt, Δt/2, Δt/4; the differences between
// successive ones must fall ≈ 4× (second order in time).  Returns the order.
double temporalOrder(bool triangles, double distortion, const IncompressibleFlowSettings& settings) {
    const int n = 16;
    const PolyMesh mesh = box(n, triangles, distortion);
    std::vector<Eigen::MatrixXd> U;
    for (int refine : {1, 2, 4})
        U.push_back(taylorGreenFlow(mesh, n, refine, settings)->U().cells());
    const double d1 = (U[0] - U[1]).cwiseAbs().maxCoeff(), d2 = (U[1] - U[2]).cwiseAbs().maxCoeff();
    const double order = std::log2(d1 / d2);
    std::printf("velocity change at t = 0.5, dt -> dt/2 -> dt/4 on %d x %d (%d non-orthogonal correctors, %s "
                "convection): %.4e, %.4e: order %.2f\n",
                n, n, settings.nNonOrthogonalCorrectors,
                settings.semiImplicitConvection ? "semi-implicit" : "explicit", d1, d2, order);
    return order;
}

void expectSecondOrderInTime(bool triangles, double distortion,
                             const IncompressibleFlowSettings& settings = {}) {
    EXPECT_GT(temporalOrder(triangles, distortion, settings), 1.7);
}

void expectSecondOrder(bool triangles, double distortion) {
    test::expectSecondOrder(taylorGreenError(16, triangles, distortion),
                            taylorGreenError(32, triangles, distortion), "at t = 0.5, 16 x 16 -> 32 x 32");
}

/// Mean |u − u_exact| at t = 0.5 over the cells within 2h of a wall and over the others.
std::pair<double, double> wallAndInteriorErrors(int n, bool triangles, double rhieChowScale) {
    const PolyMesh mesh = box(n, triangles, 0.0);
    const auto flow = taylorGreenFlow(mesh, n, 1, withSmoothing(rhieChowScale));
    const test::VelocityField exact = taylorGreen();
    double wall = 0.0, interior = 0.0;
    long nWall = 0, nInterior = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vector& x = mesh.cellCentres()[c];
        const double e =
            (Vector(flow->U().cells().row(c).transpose()) - exact(x, flow->time().value())).norm();
        if (0.5 - std::max(std::abs(x.x()), std::abs(x.y())) < 2.0 / n) {
            wall += e;
            ++nWall;
        } else {
            interior += e;
            ++nInterior;
        }
    }
    return {wall / nWall, interior / nInterior};
}

/// max over cells of |Σ_f u(x_f)·S_f| / V for the exact vortex, its values taken at the face centres: how far
/// the midpoint rule's fluxes of the exact field are from divergence-free.
double midpointDivergence(int n, bool triangles, double distortion) {
    const PolyMesh mesh = box(n, triangles, distortion);
    const FvGeometry geo(mesh);
    const test::VelocityField exact = taylorGreen();
    std::vector<double> div(mesh.nCells(), 0.0);
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        const double flux = exact(mesh.faceCentres()[f], 0.0).dot(mesh.faceAreas()[f]);
        div[mesh.owner()[f]] += flux;
        div[mesh.neighbour()[f]] -= flux;
    }
    for (const auto& b : geo.activeBoundaryFaces())
        div[mesh.owner()[b.face]] += exact(mesh.faceCentres()[b.face], 0.0).dot(mesh.faceAreas()[b.face]);
    double worst = 0.0;
    for (Label c = 0; c < mesh.nCells(); ++c)
        worst = std::max(worst, std::abs(div[c]) / mesh.cellVolumes()[c]);
    return worst;
}

} // namespace

// What is still wrong on triangular prisms (docs/validation.md, "Still open on prisms"), measured so that a
// change shows: the cells along the walls converge, the interior's error does not fall with h and is
// inversely proportional to the pressure smoothing (rhieChowScale s), the signature of a decoupled
// pressure mode that the smoothing holds down rather than of a truncation error.
TEST(ValidationTaylorGreenPrisms, TheErrorSitsInTheInteriorAndFallsWithTheSmoothingNotTheMesh) {
    std::vector<std::pair<double, double>> byMesh;
    for (int n : {16, 32, 64}) {
        byMesh.push_back(wallAndInteriorErrors(n, true, 1.0));
        std::printf("prisms %d x %d, s = 1: mean error within 2h of a wall %.3e, inside %.3e\n", n, n,
                    byMesh.back().first, byMesh.back().second);
    }
    std::vector<double> interiorByScale;
    for (double scale : {0.25, 1.0, 2.0}) {
        interiorByScale.push_back(wallAndInteriorErrors(32, true, scale).second);
        std::printf("prisms 32 x 32, s = %.2f: mean error inside %.3e\n", scale, interiorByScale.back());
    }
    EXPECT_GT(std::log2(byMesh[1].first / byMesh[2].first), 0.9);   // the wall band: about first order
    EXPECT_LT(std::log2(byMesh[1].second / byMesh[2].second), 0.5); // the interior: stalled
    EXPECT_GT(interiorByScale[0] / interiorByScale[1], 3.0);        // ≈ 1/s
    EXPECT_GT(interiorByScale[1] / interiorByScale[2], 1.6);
    // Our reading of it (docs/validation.md): the midpoint rule's face fluxes of the exact, divergence-free
    // field leave a divergence of O(h) per triangle (a cell has no opposite face to cancel its error, as a
    // hexahedron has: O(h²) there), which only the pressure smoothing can carry, through a pressure
    // error ∝ 1/smoothing.
    const double t32 = midpointDivergence(32, true, 0.0), t64 = midpointDivergence(64, true, 0.0);
    const double d32 = midpointDivergence(32, false, 0.04), d64 = midpointDivergence(64, false, 0.04);
    std::printf("max |div| of the exact field's midpoint fluxes, 32² -> 64²: prisms %.3e -> %.3e, distorted "
                "hexahedra %.3e -> %.3e\n",
                t32, t64, d32, d64);
    EXPECT_LT(std::log2(t32 / t64), 1.2);
    EXPECT_GT(std::log2(d32 / d64), 1.7);
    // With the face fluxes of a quadratic reconstruction the error falls at every refinement (the figures of
    // docs/validation.md, 16² to 128²), at first order on the finer meshes: the non-orthogonal part of the
    // pressure gradient lags a step without a corrector, an O(Δt) = O(h) error.  With one corrector as well,
    // at second order or better all the way; a corrector alone, with the default face velocity, stalls.
    double previous = 0.0, previousCorrected = 0.0;
    for (int n : {16, 32, 64, 128}) {
        const PolyMesh mesh = box(n, true, 0.0);
        IncompressibleFlowSettings corrected = withSmoothing(1.0, "quadratic");
        corrected.nNonOrthogonalCorrectors = 1;
        const double e = test::maxVelocityError(*taylorGreenFlow(mesh, n, 1, withSmoothing(1.0, "quadratic")),
                                                taylorGreen());
        const double c = test::maxVelocityError(*taylorGreenFlow(mesh, n, 1, corrected), taylorGreen());
        std::printf("prisms %d x %d, faceVelocity quadratic: max error %.3e; with a corrector %.3e\n", n, n,
                    e, c);
        if (previous > 0.0) {
            EXPECT_GT(previous / e, 1.7) << n;
            EXPECT_GT(previousCorrected / c, 3.5) << n; // order > 1.8
        }
        previous = e;
        previousCorrected = c;
    }
    IncompressibleFlowSettings linearCorrected = withSmoothing(1.0, "linear");
    linearCorrected.nNonOrthogonalCorrectors = 1;
    const auto linearError = [&](int n) {
        return test::maxVelocityError(*taylorGreenFlow(box(n, true, 0.0), n, 1, linearCorrected),
                                      taylorGreen());
    };
    const double l32 = linearError(32), l64 = linearError(64);
    std::printf("prisms, faceVelocity linear with a corrector: max error %.3e -> %.3e (32² -> 64²)\n", l32,
                l64);
    EXPECT_LT(std::log2(l32 / l64), 0.5);
}

// With the face fluxes of a quadratic reconstruction (projection.faceVelocity: quadratic) the prisms
// converge: measured max errors 7.44e-3, 1.76e-3, 7.38e-4, 3.77e-4 on 16², 32², 64², 128² (orders 2.08, 1.26,
// 0.97), where the default's stall at 2.30e-2, 1.57e-2, 1.30e-2 (docs/validation.md); the hexahedra keep
// their second order.
TEST(TaylorGreen, SecondOrderOnPrismsWithQuadraticFaceVelocity) {
    auto error = [](int n, bool triangles) {
        const PolyMesh mesh = box(n, triangles, 0.0);
        return test::maxVelocityError(*taylorGreenFlow(mesh, n, 1, withSmoothing(1.0, "quadratic")),
                                      taylorGreen());
    };
    test::expectSecondOrder(error(16, true), error(32, true),
                            "on prisms, quadratic face velocity, 16 x 16 -> 32 x 32");
    test::expectSecondOrder(error(16, false), error(32, false), "on hexahedra, quadratic face velocity");
}

// On the finer prisms the quadratic face velocity alone falls to first order (7.38e-4 -> 3.77e-4, 64² ->
// 128²): the non-orthogonal part of the pressure gradient lags a step without a corrector, an O(Δt) = O(h)
// error here, as on distorted hexahedra in time alone (below).  With one
// corrector: 7.05e-3, 1.01e-3, 1.65e-4, 3.19e-5 on 16² to 128², orders 2.8, 2.6, 2.4.
TEST(TaylorGreen, SecondOrderOnFinePrismsWithQuadraticFaceVelocityAndACorrector) {
    auto error = [](int n) {
        IncompressibleFlowSettings s = withSmoothing(1.0, "quadratic");
        s.nNonOrthogonalCorrectors = 1;
        return test::maxVelocityError(*taylorGreenFlow(box(n, true, 0.0), n, 1, s), taylorGreen());
    };
    test::expectSecondOrder(error(32), error(64),
                            "on prisms, quadratic face velocity and a corrector, 32 x 32 -> 64 x 64");
}

TEST(TaylorGreen, SecondOrderOnUniformHexes) {
    expectSecondOrder(false, 0.0);
}
TEST(TaylorGreen, SecondOrderOnDistortedHexes) {
    expectSecondOrder(false, 0.04);
}
TEST(TaylorGreen, SecondOrderInTimeOnUniformHexes) {
    expectSecondOrderInTime(false, 0.0);
}
// On non-orthogonal cells second order in time needs a non-orthogonal corrector (whose first solve starts
// from the previous step's δp); without, the non-orthogonal part of the pressure gradient lags by a step.
TEST(TaylorGreen, SecondOrderInTimeOnDistortedHexesWithACorrector) {
    expectSecondOrderInTime(false, 0.04, withCorrectors(1));
}
TEST(TaylorGreen, SecondOrderInTimeOnPrismsWithACorrector) {
    expectSecondOrderInTime(true, 0.0, withCorrectors(1));
}
TEST(TaylorGreen, FirstOrderInTimeOnDistortedHexesWithoutCorrectors) {
    const double order = temporalOrder(false, 0.04, {});
    EXPECT_GT(order, 0.8);
    EXPECT_LT(order, 1.3);
}

// What forces and probes read is the pressure at the velocity's time, pⁿ⁺½ + δp/2: at t = 0.5 it converges
// at second order in Δt, where the solver's own pⁿ⁺½, half a step behind, converges at first.
TEST(TaylorGreen, PressureAtTheVelocitysTimeIsSecondOrderInTime) {
    const int n = 16;
    const PolyMesh mesh = box(n, false, 0.0);
    std::vector<Eigen::VectorXd> now, half;
    const auto level = [](const Eigen::MatrixXd& p) { // the level is the reference cell's; compare shapes
        return Eigen::VectorXd(p.col(0).array() - p.col(0).mean());
    };
    for (int refine : {1, 2, 4}) {
        const auto flow = taylorGreenFlow(mesh, n, refine);
        now.push_back(level(flow->pressureAtVelocityTime().cells()));
        half.push_back(level(flow->p().cells()));
    }
    const auto order = [](const std::vector<Eigen::VectorXd>& p) {
        return std::log2((p[0] - p[1]).cwiseAbs().maxCoeff() / (p[1] - p[2]).cwiseAbs().maxCoeff());
    };
    std::printf("pressure change at t = 0.5, dt -> dt/2 -> dt/4: order %.2f at the velocity's time, %.2f "
                "half a step behind\n",
                order(now), order(half));
    EXPECT_GT(order(now), 1.7);
    EXPECT_LT(order(half), 1.3);
}

// The upwind-biased schemes keep second order on the smooth vortex, in space and time together: the
// limiter of limitedLinearV leaves the linear face value wherever the profile is smooth (r near 1).
// Measured (uniform hexahedra, 16² → 32² → 64²): linearUpwind 2.34, 1.88; LUST 2.12, 1.90;
// limitedLinearV 1 1.89, 1.86 (linear: 2.05, 1.91).
TEST(TaylorGreen, ConvectionSchemesAreSecondOrderOnUniformHexes) {
    for (const char* scheme : {"linearUpwind", "LUST", "limitedLinearV 1"}) {
        const double e16 = taylorGreenError(16, false, 0.0, withScheme(scheme));
        const double e32 = taylorGreenError(32, false, 0.0, withScheme(scheme));
        const double e64 = taylorGreenError(64, false, 0.0, withScheme(scheme));
        std::printf("%s: errors %.4e, %.4e, %.4e: orders %.2f, %.2f\n", scheme, e16, e32, e64,
                    std::log2(e16 / e32), std::log2(e32 / e64));
        EXPECT_GT(std::log2(e16 / e32), 1.7) << scheme;
        EXPECT_GT(std::log2(e32 / e64), 1.7) << scheme;
    }
}

// Semi-implicit convection (Crank–Nicolson about the extrapolated flux, projection.convection: semiImplicit)
// keeps second order in time, with the same meshes and correctors as the explicit convection needs, and in
// space and time together.
TEST(TaylorGreen, SemiImplicitConvectionSecondOrderInTimeOnUniformHexes) {
    expectSecondOrderInTime(false, 0.0, semiImplicit({}));
}
TEST(TaylorGreen, SemiImplicitConvectionSecondOrderInTimeOnDistortedHexesWithACorrector) {
    expectSecondOrderInTime(false, 0.04, semiImplicit(withCorrectors(1)));
}
TEST(TaylorGreen, SemiImplicitConvectionSecondOrderInTimeOnPrismsWithACorrector) {
    expectSecondOrderInTime(true, 0.0, semiImplicit(withCorrectors(1)));
}
TEST(TaylorGreen, SemiImplicitConvectionSecondOrderOnDistortedHexes) {
    test::expectSecondOrder(taylorGreenError(16, false, 0.04, semiImplicit({})),
                            taylorGreenError(32, false, 0.04, semiImplicit({})),
                            "at t = 0.5, 16 x 16 -> 32 x 32");
}
// The upwind-weighted implicit part of linearUpwind and limitedLinearV (their corrections deferred) too.
TEST(TaylorGreen, SemiImplicitConvectionSchemesSecondOrderInTime) {
    for (const char* scheme : {"linearUpwind", "LUST", "limitedLinearV 1"})
        EXPECT_GT(temporalOrder(false, 0.0, semiImplicit(withScheme(scheme))), 1.7) << scheme;
}
