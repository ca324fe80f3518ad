#pragma once
// Incompressible Navier–Stokes on a collocated unstructured mesh (paper §3.2, eq. 3.1):
//     ∂u/∂t + ∇·(u u) = −∇p + ν ∇²u,    ∇·u = 0.
//
// Time splitting: incremental pressure correction (van Kan 1986), second order in time:
//   predict  (u* − uⁿ)/Δt + [3/2 C(uⁿ) − 1/2 C(uⁿ⁻¹)] = −R(G(pⁿ⁻½)) + ν/2 ∇²(u* + uⁿ)
//            (Adams–Bashforth convection, Crank–Nicolson diffusion; the cells' pressure gradient is the
//            reconstruction R of the face gradients G_f(p) = a_f (p_N − p_P) + k_f·(∇p)_f the fluxes feel)
//   project  face fluxes φ* of u* with Rhie–Chow pressure smoothing, then
//            ∇·(Δt ∇δp) = ∇·φ*,   φⁿ⁺¹ = φ* − Δt G_f,   G_f = (∇δp)_f·S,
//            uⁿ⁺¹ = u* − Δt R(G)   (R: the cell vector of the face values, FluxReconstruction)
//   correct  pⁿ⁺½ = pⁿ⁻½ + δp
//
// Face fluxes that do not depend on Δt in a steady state ("consistent", the default), on internal faces:
//     φ* = ū*_f·S + c_f (φⁿ − ūⁿ_f·S) + D_f RC_f(pⁿ⁻½),   RC_f(p) = R(G(p))‾_f·S − G_f(p),
//     c_f = (2τ_f − Δt)/(2τ_f + Δt),  D_f = 2τ_f Δt/(2τ_f + Δt),  τ_P = V_P / (Σ_f ν a_f + ½ Σ_f |φⁿ_f|):
// the face flux keeps its memory m = φ − ū_f·S (Choi 1999; OpenFOAM's ddtCorr), which relaxes towards τ RC
// over the cell's own time scale τ (dm/dt = RC − m/τ, trapezoidal rule).  In a steady state (δp = 0,
// u* = uⁿ, φⁿ⁺¹ = φⁿ) m = τ RC: the pressure smoothing has no Δt in it, so neither has the solution.  For
// Δt ≪ τ, D → Δt (the smoothing of the former scheme), and the flux the cell correction misses
// (G − R(G)‾·S) is carried over instead of lost.  Boundary faces keep c = 0, D = Δt.  Because the cells
// feel R(G(p)) and the correction R(G(δp)), that carried flux and RC are one operator, RC(pⁿ⁻½) + RC(δp) =
// RC(pⁿ⁺½), so the memory relaxes towards the pressure of the half step (with ∇p in the cells instead,
// the carried part decays with τ and leaves an O(τ Δt) error: first order in time on non-orthogonal cells).
// "timeStepScaled" is the former φ* = ū*_f·S + Δt RC_f(pⁿ⁻½) everywhere, with the cells' least-squares
// ∇p for R(G(p)), whose steady state moves with Δt.
// `convection: semiImplicit` (fvSolution's projection) takes the convection by Crank–Nicolson instead,
// linearised about the flux extrapolated to the half step, φ̃ = 3/2 φⁿ − 1/2 φⁿ⁻¹ (second order):
//     (u* − uⁿ)/Δt + ½ M(φ̃)(u* + uⁿ) + [3/2 E(φⁿ, uⁿ) − 1/2 E(φⁿ⁻¹, uⁿ⁻¹)] = −R(G(pⁿ⁻½)) + ν/2 ∇²(u* + uⁿ),
// M the internal faces' convection with implicit weights (linear: the central ones, for linear and LUST;
// upwind for linearUpwind and limitedLinearV) and E = C − M u what the scheme adds to it (the boundary
// faces, the schemes' corrections, the explicit non-orthogonal diffusion), deferred by Adams–Bashforth.
// With explicit convection the time step is held to Courant numbers below about 0.5 (at Re 1000 on gridII
// Δt 2.5e-4, with the jets 1.25e-4); M takes that limit away, at the price of a non-symmetric velocity
// matrix assembled and solved iteratively every step (solvers.U.solver: biCGStab).
// On a fixed mesh and Δt both matrices — V/Δt + ν/2 (−∇²) for the velocity components (explicit
// convection) and −∇² for δp — are constant: they are factorised once and back-substituted every step.
// Non-orthogonal parts of the Laplacians are explicit corrections (see FvGeometry).  For δp the
// first solve takes the compact part only — the non-orthogonal part of the pressure enters the
// fluxes through pⁿ⁻½ in the Rhie–Chow term, lagged by one step as in OpenFOAM's PISO without
// non-orthogonal correctors (first order in time on non-orthogonal cells) — and each corrector re-solves
// with k_f·∇δp of the previous solve.  With correctors the first solve already takes k_f·∇δp of the
// previous step's δp, and the run is second order in time on any cells.
// Either way φⁿ⁺¹ is divergence-free to round-off, and the cell correction R(G) matches it.
// The pressure is half a step behind the velocity; what the outside reads at tⁿ⁺¹ (forces, probes,
// sensors) is pressureAtVelocityTime() = pⁿ⁺½ + δp/2.
// The face velocity whose flux is projected is ū_f, the linear interpolation of the cells ("linear", the
// default).  Its one-point flux ū_f·S of a smooth field is O(h³) from the face integral ∫_f u·dS; opposite
// faces cancel that on hexahedra, but a triangle's divergence keeps O(h), which the projection can only
// push into the pressure (through the smoothing): on prisms the error then stalls (docs/validation.md).
// "quadratic" adds the face's correction from a quadratic reconstruction of uⁿ (Hessians H of a
// quadratic least-squares fit, finiteVolume/QuadraticFit.hpp; gradients ∇u, interpolated with w):
//     q_f = S·[ ½ H:J_f − ½ w(1 − w) dᵀH d + ∇u·(x_f − x_w) ],  d = x_N − x_P,  x_w = w x_P + (1 − w) x_N,
// J_f the face's second moment about its centre: interpolation error, skewness and the face average.
// It enters ū*_f·S and ūⁿ_f·S alike (the memory is taken against the corrected flux), on internal faces.
// The boundary values of U, p and δp are evaluated together with their cell gradients
// (BoundaryConsistentGradient), so zero-gradient faces off their cells' normals (prisms) stay
// second order.
// The clock is the case's Time (io/Time.hpp), which the caller owns and passes in: Δt is the Time's
// (controlDict's in a case), and each step moves it, so that solver and runner read one index and one time.
#include <array>
#include <memory>
#include <string>

#include "core/Timer.hpp"
#include "fields/VolField.hpp"
#include "finiteVolume/ConvectionScheme.hpp"
#include "finiteVolume/FluxReconstruction.hpp"
#include "finiteVolume/FvGeometry.hpp"
#include "finiteVolume/Gradient.hpp"
#include "finiteVolume/QuadraticFit.hpp"
#include "io/Time.hpp"
#include "linalg/LinearSolver.hpp"

namespace dfdrl {

struct IncompressibleFlowSettings {
    double nu = 1e-3;
    ConvectionScheme convection; // linear (default), linearUpwind, LUST, limitedLinearV k
    GradientScheme gradient = GradientScheme::leastSquares;
    int nNonOrthogonalCorrectors = 0;             // extra pressure solves for the non-orthogonal correction
    std::string fluxInterpolation = "consistent"; // consistent | timeStepScaled (see above)
    double rhieChowScale = 1.0;          // consistent: the steady smoothing is rhieChowScale × τ RC
    std::string faceVelocity = "linear"; // linear | quadratic (see above)
    bool semiImplicitConvection = false; // convection: explicit (Adams–Bashforth) | semiImplicit (see above)
    LinearSolverSettings pressureSolver;
    LinearSolverSettings velocitySolver;
    double maxCourant = 5.0; // a larger Courant number stops the run as diverged
    Label pRefCell = 0;      // used only when no boundary fixes the pressure
    double pRefValue = 0.0;
};

/// What the last step did, for logs and divergence checks.
struct StepReport {
    double courantMax = 0.0;
    double courantMean = 0.0;
    double continuityError = 0.0; // max |Σ φ| / V · Δt over cells
    double velocityRate = 0.0; // max |uⁿ⁺¹ − uⁿ| / (Δt max |uⁿ⁺¹|) over cells: how far from steady (1/time)
};

/// Everything that carries over from one step to the next: restoring it continues the run bit
/// for bit (the RL environment resets every episode to one stored state this way).
struct FlowState {
    Eigen::MatrixXd Ucells, Uboundary, pCells, pBoundary;
    Eigen::VectorXd phi;
    Eigen::MatrixXd convOld;
    bool haveOld = false;
    Eigen::VectorXd phiOld; // φⁿ⁻¹ (semi-implicit convection)
    bool haveOldFlux = false;
    CellGradients gradU, gradP;
    Eigen::MatrixXd pressureIncrement; // the last δp (the next step's non-orthogonal predictor)
    bool havePressureIncrement = false;
    double time = 0.0; // the Time's clock
    long timeIndex = 0;
};

class IncompressibleFlow {
public:
    /// U (3 components) and p (1 component) must have a condition on every non-empty patch.  `time`
    /// must outlive the flow; the boundary values start at its current value.
    IncompressibleFlow(const PolyMesh& mesh, Time& time, VolField U, VolField p,
                       const IncompressibleFlowSettings& settings);
    IncompressibleFlow(const IncompressibleFlow&) = delete;
    IncompressibleFlow& operator=(const IncompressibleFlow&) = delete;

    /// Advances one time step of Δt and increments the Time; throws DivergenceError on NaN or a runaway
    /// Courant number.
    const StepReport& advance();

    const Time& time() const { return time_; }
    /// Sets the Time to t, step `index`, and evaluates the boundary conditions there (a start).
    void setTime(double t, long index);
    const IncompressibleFlowSettings& settings() const { return settings_; }

    const PolyMesh& mesh() const { return mesh_; }
    const FvGeometry& geometry() const { return geo_; }
    VolField& U() { return U_; }
    const VolField& U() const { return U_; }
    /// The solver's pressure pⁿ⁺½ (half a step behind U: what a restart needs); the mutable one is for
    /// setting it.
    VolField& p() {
        pressureNowCurrent_ = false;
        return p_;
    }
    const VolField& p() const { return p_; }
    /// The pressure at the time of U, pⁿ⁺¹ = pⁿ⁺½ + δp/2 (second order): what forces, probes and sensors
    /// read.  With pⁿ⁺½ instead, the pressure and viscous parts of a force are half a step apart, and an
    /// oscillating force's amplitude is first order in Δt (docs/validation.md).
    const VolField& pressureAtVelocityTime() const;
    /// Face volume fluxes φ = u_f · S_f (all faces); the mutable one is for setting them (a restart).
    Eigen::VectorXd& phi() {
        fluxSumsCurrent_ = false;
        return phi_;
    }
    const Eigen::VectorXd& phi() const { return phi_; }

    /// The old convection term C(uⁿ⁻¹) (cell integrals Σ φ_f u_f) that Adams–Bashforth needs;
    /// written with each time so that a restart continues bit for bit.
    const Eigen::MatrixXd& oldConvection() const { return convOld_; }
    bool hasOldConvection() const { return haveOld_; }
    void setOldConvection(const Eigen::MatrixXd& convOld);

    /// The previous step's face fluxes φⁿ⁻¹, from which semi-implicit convection extrapolates the
    /// convecting flux (written with each time as phi_0 for the same reason).
    const Eigen::VectorXd& oldFlux() const { return phiOld_; }
    bool hasOldFlux() const { return haveOldFlux_; }
    void setOldFlux(const Eigen::VectorXd& phiOld);

    /// The last step's pressure increment δp = pⁿ⁺½ − pⁿ⁻½, where the non-orthogonal correctors of the
    /// next step start (written with each time when there are correctors, for the same reason).
    const Eigen::MatrixXd& pressureIncrement() const { return dp_.cells(); }
    bool hasPressureIncrement() const { return previousIncrement_; }
    void setPressureIncrement(const Eigen::MatrixXd& dp);

    /// Sets φ from the current U (interpolated, boundary values on the boundary) and removes its
    /// divergence with one projection; call after setting an initial U.
    void initialiseFluxes();

    /// Re-evaluates the boundary values of U after the conditions of `patches` changed outside a time
    /// step (a control signal was set), so that the next step starts from them.  Of ∇U only the rows
    /// of the patches' cells are recomputed (the same values as a whole evaluation, to the bit).
    void boundaryConditionsChanged(const std::vector<Label>& patches);

    /// A copy of the state (fields, fluxes, the time-integration history, the Time's clock), and its
    /// restoration.  The boundary conditions' own parameters (e.g. a jet amplitude) are not part of it.
    FlowState saveState() const;
    void restoreState(const FlowState& state);

    const StepReport& lastStep() const { return report_; }
    const PhaseTimers& timers() const { return timers_; }
    std::string describeSolvers() const;
    /// The iterative solvers' iterations so far, one entry per solver, e.g. "U0,1: 4.2 per solve (at
    /// most 7)"; empty when every solver is direct.
    std::vector<std::string> solverIterations() const;

private:
    void buildMatrices();
    void predictVelocity();
    // φ*; withMemory: carry (φⁿ − ūⁿ_f·S) over (false for the start-up projection, whose φ is not yet a
    // flux).
    void computePredictedFluxes(bool withMemory);
    // Σ_f ν a_f per cell (the viscous part of τ's operator), once.
    void buildViscousDiagonal();
    // τ_P from φⁿ (consistent interpolation); the faces' c_f and D_f follow from it in the flux loop.
    void updateCellTimeScales();
    // predictNonOrthogonal: the first solve's non-orthogonal part from the previous δp (false: left out).
    void solvePressureCorrection(bool predictNonOrthogonal);
    // rhs += Σ_f k_f·(∇δp)_f of `grad` per cell (internal faces and pressure-fixed boundary faces).
    void addNonOrthogonalPart(Eigen::VectorXd& rhs, const CellGradients& grad) const;
    void correct(bool updatePressure);
    void checkDivergence();
    // Boundary values of U from its cells (with the skew correction), and gradU_ = ∇U, the same
    // way after every step and on (re)start so that a restart continues bit for bit.
    void evaluateVelocityBoundary();
    // The same for p and gradP_ = ∇p, whenever p changes (and updatePressureForce()).
    void evaluatePressureBoundary();
    // Both fields' boundary conditions at the Time's value, then the two above (a start).
    void updateBoundaries();
    // G_f(p) and the cells' pressure gradient from them, R(G(p)) (consistent; ∇p for timeStepScaled).
    void updatePressureForce();
    // The cells' pressure gradient: R(G(p)) with consistent fluxes, the least-squares ∇p otherwise.
    const CellGradients& cellPressureGradient() const { return consistent_ ? pressureForce_ : gradP_; }
    // G_f(q) = a_f (q_N − q_P) + k_f·(∇q)_f (without the k part if grad is null) on internal faces and
    // faces where p is prescribed, 0 on the others (the velocity is prescribed there).
    void faceNormalGradient(const VolField& q, const CellGradients* grad, Eigen::VectorXd& G) const;

    // k_f·(∇φ)_f of one component on an internal face, the face gradient interpolated from the cells.
    inline double nonOrthFlux(Label face, const CellGradients& grad, int component) const;
    // conv_ = C(uⁿ) = Σ_f φ_f u_f (semi-implicit: E, without M's part) and
    // rhsU_ = Σ_f [ν/2 a_f (u_N − u_P) + ν k_f·(∇u)_f], per cell and
    // solved component, in one pass over the faces and one over the non-orthogonal ones
    // (K: the convection scheme; NC: the number of solved components; SemiImplicit: convection's M part left
    // out).
    template <ConvectionKind K, int NC, bool SemiImplicit> void explicitFaceTerms();
    template <ConvectionKind K> void explicitFaceTermsFor(std::size_t nComponents);
    // Semi-implicit convection: the matrix part ½ M(φ̃) into convectionValues_ and −½ M(φ̃) uⁿ into rhsU_
    // (explicitFaceTerms leaves E in conv_).
    void implicitConvection();
    // The positions of a face's four entries (PP, PN, NP, NN) in the velocity matrices' value arrays.
    void locateFaceEntries(const SparseMatrix& A);

    const PolyMesh& mesh_;
    Time& time_;
    FvGeometry geo_;
    IncompressibleFlowSettings settings_;
    VolField U_;
    VolField p_;
    VolField dp_;                  // δp, with the pressure's condition types and zero reference values
    mutable VolField pressureNow_; // pressureAtVelocityTime(), made when asked for
    mutable bool pressureNowCurrent_ = false; // it belongs to p_ and dp_ as they are
    Eigen::VectorXd phi_;

    bool haveOld_ = false; // convOld_ holds C(uⁿ⁻¹) (semi-implicit: E(φⁿ⁻¹, uⁿ⁻¹))
    Eigen::VectorXd phiOld_, phiPrevious_; // φⁿ⁻¹, and φⁿ kept during a step (semi-implicit convection)
    bool haveOldFlux_ = false;
    std::vector<SparseMatrix> velocityBase_; // per group: V/Δt + ν/2 (−∇²) (semi-implicit convection)
    SparseMatrix velocityMatrix_;            // the step's: base + ½ M(φ̃)
    Eigen::VectorXd convectionValues_;       // ½ M(φ̃) in the matrices' pattern
    std::vector<std::array<int, 4>> faceEntries_; // per internal face (locateFaceEntries)

    // Gradients consistent with the boundary values (finiteVolume/Gradient.hpp), one per field.
    std::unique_ptr<BoundaryConsistentGradient> gradientU_, gradientP_, gradientDp_;
    FluxReconstruction reconstruction_;
    std::unique_ptr<QuadraticFit> quadraticFit_; // faceVelocity: quadratic
    std::vector<SymmetricMatrix> faceMoment_;    // J_f of the internal faces (quadratic)
    Eigen::MatrixXd hessianU_;                   // H of uⁿ (quadratic)
    Eigen::VectorXd fluxQuadrature_;             // q_f of uⁿ on the internal faces (quadratic)
    /// q_f of the current U (faceVelocity: quadratic).
    void updateFluxQuadrature();
    std::vector<Label> changedPatches_;            // boundaryConditionsChanged's last patches,
    BoundaryConsistentGradient::Rows changedRows_; // and the rows of ∇U they enter
    bool keepVelocityGradient_ = false;   // gradU_ is kept current with U (non-orthogonal or skewed boundary)
    bool skewedVelocityBoundary_ = false; // some extrapolated face of U is off its owner's normal

    // work arrays
    Eigen::MatrixXd conv_, convOld_;
    CellGradients gradP_, gradU_;
    CellGradients pressureForce_;          // R(G(p)), kept with consistent fluxes (see updatePressureForce)
    bool consistent_ = true;               // fluxInterpolation: consistent
    Eigen::VectorXd pressureFaceGradient_; // G_f(p)
    CellGradients gradDp_;           // ∇δp of the last corrector's k_f·∇δp (unused without correctors)
    bool correctedNonOrth_ = false;  // this step's δp solve had a non-orthogonal part
    bool previousIncrement_ = false; // dp_ holds the last step's δp
    Eigen::VectorXd faceCorrection_; // G_f on every face (0 where the velocity is prescribed)
    CellGradients cellCorrection_;   // R(G)
    Eigen::MatrixXd rhsU_, Ustar_, UstarB_;
    Eigen::VectorXd phiStar_, divStar_, rhsP_;
    Eigen::VectorXd viscousDiagonal_, cellTimeScale_;       // Σ ν a_f and τ_P per cell
    std::vector<Eigen::MatrixXd> groupRhs_, groupSolution_; // per velocity solver: its components' columns
    Eigen::VectorXd sumAbsPhi_, netPhi_; // per cell: Σ|φ| and Σφ of the new fluxes (correct)
    bool fluxSumsCurrent_ = false;       // sumAbsPhi_ belongs to phi_ as it is

    // solvers: one per distinct velocity-component matrix, one for δp
    std::vector<int> components_;                   // solved components (2 in 2D)
    std::vector<std::vector<int>> componentGroups_; // components sharing a matrix
    std::vector<std::unique_ptr<LinearSolver>> velocitySolvers_;
    std::unique_ptr<LinearSolver> pressureSolver_;
    bool pressureFixedSomewhere_ = false;
    std::vector<char> pressureFixedPatch_; // per patch: p prescribed (flux corrected there)

    StepReport report_;
    PhaseTimers timers_;
};

} // namespace dfdrl
