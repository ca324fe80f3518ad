#include "solvers/IncompressibleFlow.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "finiteVolume/DiffusionMatrix.hpp"
#include "finiteVolume/FaceSums.hpp"

namespace dfdrl {

namespace {
/// body(bc, i, f) for face f, the i-th, of every patch that has a condition in `field`.
template <class Body> void forEachConditionFace(const VolField& field, Body&& body) {
    for (Label pi = 0; pi < static_cast<Label>(field.mesh().patches().size()); ++pi)
        if (const BoundaryCondition* bc = field.condition(pi))
            for (Label i = 0; i < bc->patch().size; ++i)
                body(*bc, i, bc->patch().start + i);
}
} // namespace

double IncompressibleFlow::nonOrthFlux(Label f, const CellGradients& grad, int component) const {
    // k_f · (∇φ)_f with the face gradient interpolated linearly from the cells
    const Label P = mesh_.owner()[f], N = mesh_.neighbour()[f];
    const double w = geo_.weights()[f];
    const Eigen::Map<const Vector> gP(grad.data() + P * grad.cols() + 3 * component);
    const Eigen::Map<const Vector> gN(grad.data() + N * grad.cols() + 3 * component);
    return geo_.nonOrthCorrection()[f].dot(w * gP + (1.0 - w) * gN);
}

IncompressibleFlow::IncompressibleFlow(const PolyMesh& mesh, Time& time, VolField U, VolField p,
                                       const IncompressibleFlowSettings& settings)
    : mesh_(mesh), time_(time), geo_(mesh), settings_(settings), U_(std::move(U)), p_(std::move(p)),
      dp_("dp", mesh, 1, p_.dimensions()), pressureNow_("p", mesh, 1, p_.dimensions()),
      phi_(Eigen::VectorXd::Zero(mesh.nFaces())), reconstruction_(geo_) {
    if (U_.nComponents() != 3 || p_.nComponents() != 1)
        throw Error("IncompressibleFlow: U must be a vector field and p a scalar field");
    if (settings_.fluxInterpolation != "consistent" && settings_.fluxInterpolation != "timeStepScaled")
        throw InputError(
            fmt::format("unknown fluxInterpolation '{}'; valid choices are: consistent, timeStepScaled",
                        settings_.fluxInterpolation));
    consistent_ = settings_.fluxInterpolation == "consistent";
    if (!(settings_.rhieChowScale > 0.0) || !std::isfinite(settings_.rhieChowScale))
        throw InputError(
            fmt::format("rhieChowScale must be positive and finite, not {}", settings_.rhieChowScale));
    if (settings_.faceVelocity != "linear" && settings_.faceVelocity != "quadratic")
        throw InputError(fmt::format("unknown faceVelocity '{}'; valid choices are: linear, quadratic",
                                     settings_.faceVelocity));
    U_.checkConditions();
    p_.checkConditions();
    for (int d = 0; d < 3; ++d)
        if (mesh.solutionDirections()[d])
            components_.push_back(d);

    // δp: prescribed (0) wherever p is prescribed, zero gradient elsewhere.
    const Label nPatches = static_cast<Label>(mesh.patches().size());
    pressureFixedPatch_.assign(nPatches, 0);
    for (Label i = 0; i < nPatches; ++i) {
        const BoundaryCondition* bc = p_.condition(i);
        if (!bc)
            continue;
        if (!bc->fixesValue() && !bc->isZeroGradient())
            throw InputError(fmt::format("patch '{}': the pressure condition must fix the value or have zero "
                                         "gradient on the whole patch",
                                         mesh.patches()[i].name));
        const bool fixed = bc->fixesValue() && bc->size() > 0;
        pressureFixedPatch_[i] = fixed;
        pressureFixedSomewhere_ = pressureFixedSomewhere_ || fixed;
        Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(1, 1);
        class DeltaCondition : public BoundaryCondition {
        public:
            DeltaCondition(const PolyMesh& m, Label patch, bool fixed) : BoundaryCondition(m, patch, 1) {
                weight_.setConstant(fixed ? 1.0 : 0.0);
            }
            std::string type() const override { return "deltaP"; }
        };
        dp_.setCondition(i, std::make_unique<DeltaCondition>(mesh, i, fixed));
    }

    gradientU_ = std::make_unique<BoundaryConsistentGradient>(geo_, U_, settings_.gradient);
    gradientP_ = std::make_unique<BoundaryConsistentGradient>(geo_, p_, settings_.gradient);
    gradientDp_ = std::make_unique<BoundaryConsistentGradient>(geo_, dp_, settings_.gradient);
    skewedVelocityBoundary_ = gradientU_->correctsAnyCell();
    keepVelocityGradient_ = !geo_.isOrthogonal() || skewedVelocityBoundary_;
    if (settings_.faceVelocity == "quadratic") {
        quadraticFit_ = std::make_unique<QuadraticFit>(geo_);
        keepVelocityGradient_ = true; // the skewness part of q_f
        faceMoment_ = faceSecondMoments(mesh);
        fluxQuadrature_.setZero(mesh.nInternalFaces());
    }

    const Label n = mesh.nCells(), nB = mesh.nFaces() - mesh.nInternalFaces();
    conv_.setZero(n, 3);
    convOld_.setZero(n, 3);
    rhsU_.setZero(n, 3);
    Ustar_.setZero(n, 3);
    UstarB_.setZero(nB, 3);
    phiStar_.setZero(mesh.nFaces());
    divStar_.setZero(n);
    rhsP_.setZero(n);
    gradDp_.setZero(n, 3);
    faceCorrection_.setZero(mesh.nFaces());
    phiOld_.setZero(mesh.nFaces());

    buildMatrices();
    updateBoundaries();
}

void IncompressibleFlow::evaluateVelocityBoundary() {
    if (keepVelocityGradient_) // the non-orthogonal correction needs ∇U, skewed boundary faces too
        gradientU_->evaluate(U_, gradU_);
    else
        U_.evaluateBoundary();
}

void IncompressibleFlow::boundaryConditionsChanged(const std::vector<Label>& patches) {
    if (!keepVelocityGradient_)
        return U_.evaluateBoundary();
    if (patches != changedPatches_) {
        changedRows_ = gradientU_->rowsOf(patches);
        changedPatches_ = patches;
    }
    gradientU_->evaluateRows(U_, gradU_, changedRows_);
}

void IncompressibleFlow::evaluatePressureBoundary() {
    gradientP_->evaluate(p_, gradP_);
    updatePressureForce();
}

void IncompressibleFlow::faceNormalGradient(const VolField& q, const CellGradients* grad,
                                            Eigen::VectorXd& G) const {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Label nI = mesh_.nInternalFaces();
    const auto& a = geo_.deltaCoeffs();
    const auto& k = geo_.nonOrthCorrection();
    const Eigen::MatrixXd& qc = q.cells();
    const Eigen::MatrixXd& qb = q.boundary();
    // Every internal face is written below; the boundary's stay 0 where the velocity is prescribed
    // (the flux is final there).
    G.resize(mesh_.nFaces());
    G.tail(mesh_.nFaces() - nI).setZero();
    for (Label f = 0; f < nI; ++f)
        G[f] = a[f] * (qc(nei[f], 0) - qc(own[f], 0));
    if (grad) // over the faces the pressure equation corrects (addNonOrthogonalPart), a third of gridII's
        for (const Label f : geo_.nonOrthogonalFaces())
            G[f] += nonOrthFlux(f, *grad, 0);
    for (const auto& b : geo_.activeBoundaryFaces())
        if (pressureFixedPatch_[b.patch]) {
            const Label f = b.face, P = own[f];
            G[f] = a[f] * (qb(f - nI, 0) - qc(P, 0));
            if (grad)
                for (int c : components_)
                    G[f] += k[f][c] * (*grad)(P, c);
        }
}

void IncompressibleFlow::updatePressureForce() {
    faceNormalGradient(p_, geo_.isOrthogonal() ? nullptr : &gradP_, pressureFaceGradient_);
    if (consistent_)
        reconstruction_.reconstruct(pressureFaceGradient_, pressureForce_);
}

void IncompressibleFlow::buildMatrices() {
    const Label n = mesh_.nCells();
    const double dt = time_.deltaT();
    const Eigen::Map<const Eigen::VectorXd> V(mesh_.cellVolumes().data(), n);

    // Velocity: components with identical boundary weights share one factorisation.
    componentGroups_.clear();
    velocitySolvers_.clear();
    groupRhs_.clear();
    groupSolution_.clear();
    for (int c : components_) {
        bool placed = false;
        for (auto& g : componentGroups_)
            if (sameBoundaryWeights(U_, g.front(), c)) {
                g.push_back(c);
                placed = true;
                break;
            }
        if (!placed)
            componentGroups_.push_back({c});
    }
    const Eigen::VectorXd massDiag = V / dt;
    velocityBase_.clear();
    for (const auto& g : componentGroups_) {
        auto solver = linearSolvers().create(settings_.velocitySolver.solver, {}, settings_.velocitySolver);
        SparseMatrix A = assembleDiffusionMatrix(geo_, 0.5 * settings_.nu, massDiag, U_, g.front());
        if (settings_.semiImplicitConvection) { // the matrix is completed every step (predictVelocity)
            if (!solver->acceptsNonSymmetric())
                throw InputError(
                    fmt::format("semi-implicit convection makes the velocity matrix non-symmetric; "
                                "the U solver '{}' needs a symmetric one (use biCGStab)",
                                settings_.velocitySolver.solver));
            if (velocityBase_.empty())
                locateFaceEntries(A);
            else if (A.nonZeros() != velocityBase_.front().nonZeros()) // one pattern: faceEntries_ serve all
                throw Error("the velocity components' matrices differ in their patterns");
            velocityBase_.push_back(std::move(A));
        } else {
            solver->setMatrix(A);
        }
        velocitySolvers_.push_back(std::move(solver));
        groupRhs_.emplace_back(n, g.size());
        groupSolution_.emplace_back(n, g.size());
    }

    Eigen::VectorXd refDiag = Eigen::VectorXd::Zero(n);
    if (!pressureFixedSomewhere_) {
        if (settings_.pRefCell < 0 || settings_.pRefCell >= n)
            throw InputError(
                fmt::format("pRefCell {} is not a cell of the mesh (0..{})", settings_.pRefCell, n - 1));
        // Pins the otherwise undetermined constant of δp (like OpenFOAM's setReference).
        refDiag[settings_.pRefCell] = geo_.deltaCoeffs()[0];
    }
    pressureSolver_ = linearSolvers().create(settings_.pressureSolver.solver, {}, settings_.pressureSolver);
    pressureSolver_->setMatrix(assembleDiffusionMatrix(geo_, 1.0, refDiag, dp_, 0));
    buildViscousDiagonal();
}

void IncompressibleFlow::buildViscousDiagonal() {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& a = geo_.deltaCoeffs();
    viscousDiagonal_.setZero(mesh_.nCells());
    for (Label f = 0; f < mesh_.nInternalFaces(); ++f) {
        viscousDiagonal_[own[f]] += settings_.nu * a[f];
        viscousDiagonal_[nei[f]] += settings_.nu * a[f];
    }
    for (const auto& b : geo_.activeBoundaryFaces())
        if (!pressureFixedPatch_[b.patch])
            viscousDiagonal_[own[b.face]] += settings_.nu * a[b.face];
}

void IncompressibleFlow::updateCellTimeScales() {
    const Label n = mesh_.nCells();
    if (!fluxSumsCurrent_) { // after a restart or a restored state: Σ|φ| as correct() sums it, in its order
        const auto& own = mesh_.owner();
        sumAbsPhi_.setZero(n);
        accumulateFaceSums<1>(mesh_, {sumAbsPhi_.data()}, {1.0},
                              [&](Label f, Label, Label, double* v) { v[0] = std::abs(phi_[f]); });
        for (const auto& b : geo_.activeBoundaryFaces())
            sumAbsPhi_[own[b.face]] += std::abs(phi_[b.face]);
        fluxSumsCurrent_ = true;
    }
    // τ_P = s V_P / A'_P, A'_P = Σ_f ν a_f + ½ Σ_f |φ_f|: the diagonal of the momentum operator without its
    // time derivative (diffusion, and convection as an upwind scheme would have it): how long the cell takes
    // to exchange momentum with its neighbours.  It has no Δt in it, so neither has the steady smoothing τ
    // RC. s = rhieChowScale: the smoothing is a consistent error term, and how much of it a mesh tolerates
    // differs (docs/validation.md measures the lift amplitude against s).
    cellTimeScale_.resize(n);
    const double scale = settings_.rhieChowScale;
    for (Label P = 0; P < n; ++P) {
        const double diagonal = viscousDiagonal_[P] + 0.5 * sumAbsPhi_[P];
        cellTimeScale_[P] = diagonal > 0.0 ? scale * mesh_.cellVolumes()[P] / diagonal : 1e300;
    }
}

std::string IncompressibleFlow::describeSolvers() const {
    std::string s = "p: " + pressureSolver_->description();
    for (std::size_t g = 0; g < componentGroups_.size(); ++g)
        s +=
            fmt::format("; U{}: {}", fmt::join(componentGroups_[g], ","), velocitySolvers_[g]->description());
    return s;
}

std::vector<std::string> IncompressibleFlow::solverIterations() const {
    std::vector<std::string> lines;
    const auto add = [&](const std::string& name, const LinearSolver& solver) {
        if (const IterationCount* count = solver.iterations(); count && count->solves > 0)
            lines.push_back(
                fmt::format("{}: {:.2f} per solve (at most {})", name, count->mean(), count->most));
    };
    add("p", *pressureSolver_);
    for (std::size_t g = 0; g < componentGroups_.size(); ++g)
        add(fmt::format("U{}", fmt::join(componentGroups_[g], ",")), *velocitySolvers_[g]);
    return lines;
}

void IncompressibleFlow::setTime(double t, long index) {
    time_.setTime(t, index);
    updateBoundaries();
}

void IncompressibleFlow::updateBoundaries() {
    U_.updateBoundary(time_.value());
    evaluateVelocityBoundary();
    p_.updateBoundary(time_.value());
    evaluatePressureBoundary();
}

void IncompressibleFlow::setOldConvection(const Eigen::MatrixXd& convOld) {
    if (convOld.rows() != mesh_.nCells() || convOld.cols() != 3)
        throw Error("setOldConvection: wrong size");
    convOld_ = convOld;
    haveOld_ = true;
}

void IncompressibleFlow::setOldFlux(const Eigen::VectorXd& phiOld) {
    if (phiOld.size() != mesh_.nFaces())
        throw Error("setOldFlux: wrong size");
    phiOld_ = phiOld;
    haveOldFlux_ = true;
}

void IncompressibleFlow::setPressureIncrement(const Eigen::MatrixXd& dp) {
    if (dp.rows() != mesh_.nCells() || dp.cols() != 1)
        throw Error("setPressureIncrement: wrong size");
    dp_.cells() = dp;
    dp_.evaluateBoundary();
    previousIncrement_ = true;
    pressureNowCurrent_ = false;
}

const VolField& IncompressibleFlow::pressureAtVelocityTime() const {
    if (!pressureNowCurrent_) {
        pressureNow_.cells() = p_.cells();
        pressureNow_.boundary() = p_.boundary();
        if (previousIncrement_) { // none before the first step: p is then the initial one, at U's time
            pressureNow_.cells() += 0.5 * dp_.cells();
            pressureNow_.boundary() += 0.5 * dp_.boundary();
        }
        pressureNowCurrent_ = true;
    }
    return pressureNow_;
}

template <ConvectionKind K, int NC, bool SemiImplicit> void IncompressibleFlow::explicitFaceTerms() {
    const auto& own = mesh_.owner();
    const Label nI = mesh_.nInternalFaces();
    const auto& w = geo_.weights();
    const auto& a = geo_.deltaCoeffs();
    const auto& k = geo_.nonOrthCorrection();
    const auto& Cc = mesh_.cellCentres();
    const auto& Cf = mesh_.faceCentres();
    const Eigen::MatrixXd& U = U_.cells();
    const Eigen::MatrixXd& Ub = U_.boundary();
    const double gammaCompact = 0.5 * settings_.nu, gammaNonOrth = settings_.nu;
    const bool nonOrth = !geo_.isOrthogonal();
    // One pass over the faces for both: the convective flux φ_f u_f and the compact diffusive
    // flux γc a_f (u_N − u_P) of each component; γn k_f·(∇u)_f on the non-orthogonal faces after.
    int comps[NC];
    const double* u[NC];
    std::array<double*, 2 * NC> sums;
    std::array<double, 2 * NC> fluxSign;
    for (int i = 0; i < NC; ++i) {
        comps[i] = components_[i];
        u[i] = U.col(comps[i]).data();
        conv_.col(comps[i]).setZero(); // the other components' columns stay zero from the start
        rhsU_.col(comps[i]).setZero();
        sums[i] = conv_.col(comps[i]).data();
        sums[NC + i] = rhsU_.col(comps[i]).data();
        fluxSign[i] = fluxSign[NC + i] = -1.0;
    }
    const double limiterK = settings_.convection.k;
    accumulateFaceSums<2 * NC>(mesh_, sums, fluxSign, [&](Label f, Label P, Label N, double* v) {
        const double phiF = phi_[f], aF = gammaCompact * a[f];
        const bool fromP = phiF >= 0.0;
        const Label C = fromP ? P : N, D = fromP ? N : P;
        double uP[NC], uN[NC], uf[NC];
        const double* gC[NC];
        for (int i = 0; i < NC; ++i) {
            uP[i] = u[i][P];
            uN[i] = u[i][N];
            gC[i] = gradU_.data() + C * gradU_.cols() + 3 * comps[i]; // read only by schemes that need it
        }
        Vector toFace = Vector::Zero(), d = Vector::Zero(); // the geometry only the upwind-biased schemes use
        if constexpr (K != ConvectionKind::linear) {
            toFace = Cf[f] - Cc[C];
            d = Cc[D] - Cc[C];
        }
        convectedFaceValue<K, NC>(uP, uN, w[f], fromP, gC, toFace, d, limiterK, uf);
        if constexpr (SemiImplicit) { // E: what the scheme adds to M's face value (nothing for linear)
            const ImplicitWeights m = implicitWeights(K, w[f], fromP);
            for (int i = 0; i < NC; ++i)
                uf[i] = K == ConvectionKind::linear ? 0.0 : uf[i] - (m.owner * uP[i] + m.neighbour * uN[i]);
        }
        for (int i = 0; i < NC; ++i) {
            v[i] = phiF * uf[i];
            v[NC + i] = aF * (uN[i] - uP[i]);
        }
    });
    // The non-orthogonal diffusion is explicit: it joins the convection term (as −ν k_f·(∇u)_f) so that
    // Adams–Bashforth extrapolates it to tⁿ⁺½ too (taken at tⁿ alone it lags the implicit half by a step: an
    // O(Δt) error on non-orthogonal cells).
    if (nonOrth) {
        std::array<double*, NC> explicitSums;
        std::array<double, NC> sign;
        for (int i = 0; i < NC; ++i) {
            explicitSums[i] = sums[i];
            sign[i] = -1.0;
        }
        accumulateFaceSums<NC>(
            mesh_, explicitSums, sign,
            [&](Label f, Label, Label, double* v) {
                for (int i = 0; i < NC; ++i)
                    v[i] = -gammaNonOrth * nonOrthFlux(f, gradU_, comps[i]);
            },
            &geo_.nonOrthogonalFaces());
    }
    // Boundary faces: convection with the face value; only the prescribed part (w) carries a
    // diffusive flux, with its own non-orthogonal correction  w [a_b (u_ref − u_P) + k_b·∇u_P].
    forEachConditionFace(U_, [&](const BoundaryCondition& bc, Label i, Label f) {
        const Label P = own[f];
        for (int c : components_) {
            conv_(P, c) += phi_[f] * Ub(f - nI, c);
            const double wc = bc.valueFraction()(i, c);
            if (wc == 0.0)
                continue;
            rhsU_(P, c) += gammaCompact * a[f] * wc * (bc.refValue()(i, c) - U(P, c));
            if (nonOrth) {
                const Eigen::Map<const Vector> g(gradU_.data() + P * gradU_.cols() + 3 * c);
                conv_(P, c) -= gammaNonOrth * wc * k[f].dot(g);
            }
        }
    });
}

template <ConvectionKind K> void IncompressibleFlow::explicitFaceTermsFor(std::size_t nComponents) {
    const bool semi = settings_.semiImplicitConvection;
    if (nComponents == 1)
        semi ? explicitFaceTerms<K, 1, true>() : explicitFaceTerms<K, 1, false>();
    else if (nComponents == 2)
        semi ? explicitFaceTerms<K, 2, true>() : explicitFaceTerms<K, 2, false>();
    else
        semi ? explicitFaceTerms<K, 3, true>() : explicitFaceTerms<K, 3, false>();
}

void IncompressibleFlow::locateFaceEntries(const SparseMatrix& A) {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    auto position = [&](Label row, Label col) {
        const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[col];
        const int* end = A.innerIndexPtr() + A.outerIndexPtr()[col + 1];
        const int* it = std::lower_bound(begin, end, static_cast<int>(row));
        if (it == end || *it != row)
            throw Error(fmt::format("the velocity matrix has no entry ({}, {})", row, col));
        return static_cast<int>(it - A.innerIndexPtr());
    };
    faceEntries_.resize(mesh_.nInternalFaces());
    for (Label f = 0; f < mesh_.nInternalFaces(); ++f) {
        const Label P = own[f], N = nei[f];
        faceEntries_[f] = {position(P, P), position(P, N), position(N, P), position(N, N)};
    }
    convectionValues_.setZero(A.nonZeros());
}

void IncompressibleFlow::implicitConvection() {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& w = geo_.weights();
    const Eigen::MatrixXd& U = U_.cells();
    const ConvectionKind kind = settings_.convection.kind;
    convectionValues_.setZero();
    double* m = convectionValues_.data();
    for (Label f = 0; f < mesh_.nInternalFaces(); ++f) {
        const Label P = own[f], N = nei[f];
        const double half = 0.5 * (haveOldFlux_ ? 1.5 * phi_[f] - 0.5 * phiOld_[f] : phi_[f]); // ½ φ̃
        const ImplicitWeights wt = implicitWeights(kind, w[f], half >= 0.0);
        const std::array<int, 4>& e = faceEntries_[f];
        m[e[0]] += half * wt.owner;
        m[e[1]] += half * wt.neighbour;
        m[e[2]] -= half * wt.owner;
        m[e[3]] -= half * wt.neighbour;
        for (int c : components_) {
            const double explicitHalf = half * (wt.owner * U(P, c) + wt.neighbour * U(N, c));
            rhsU_(P, c) -= explicitHalf;
            rhsU_(N, c) += explicitHalf;
        }
    }
}

void IncompressibleFlow::predictVelocity() {
    const Label n = mesh_.nCells();
    const double dt = time_.deltaT(), nu = settings_.nu;
    const auto& V = mesh_.cellVolumes();

    // Explicit terms at tⁿ: convection (Adams–Bashforth) and half the diffusion.
    {
        ScopedTimer t(timers_["explicit terms"]);
        // gradU_ holds ∇uⁿ where evaluateVelocityBoundary keeps it; the schemes other than linear need it
        // too.
        if (settings_.convection.needsGradient() && !keepVelocityGradient_)
            cellGradient(geo_, U_, settings_.gradient, gradU_);
        // conv_ = C(uⁿ); rhsU_ = ν/2 ∇²uⁿ with the non-orthogonal part of the implicit half lagged
        // to tⁿ (so ν in all)
        switch (settings_.convection.kind) {
        case ConvectionKind::linear:
            explicitFaceTermsFor<ConvectionKind::linear>(components_.size());
            break;
        case ConvectionKind::linearUpwind:
            explicitFaceTermsFor<ConvectionKind::linearUpwind>(components_.size());
            break;
        case ConvectionKind::LUST:
            explicitFaceTermsFor<ConvectionKind::LUST>(components_.size());
            break;
        case ConvectionKind::limitedLinearV:
            explicitFaceTermsFor<ConvectionKind::limitedLinearV>(components_.size());
        }
        if (settings_.semiImplicitConvection)
            implicitConvection();
        const double c0 = haveOld_ ? 1.5 : 1.0, c1 = haveOld_ ? -0.5 : 0.0;
        // the cells' pressure gradient of pⁿ⁻½, left by correct() (or setTime)
        const CellGradients& force = cellPressureGradient();
        for (int c : components_) { // by columns: the loop over the cells vectorises
            double* rhs = rhsU_.col(c).data();
            const double* u = U_.cells().col(c).data();
            const double* conv = conv_.col(c).data();
            const double* convOld = convOld_.col(c).data();
            const double* g = force.data() + c; // row-major: 3 per cell
            for (Label P = 0; P < n; ++P)
                rhs[P] += V[P] / dt * u[P] - c0 * conv[P] - c1 * convOld[P] - V[P] * g[3 * P];
        }
    }

    // Boundary values at tⁿ⁺¹ enter the implicit half.
    U_.updateBoundary(time_.nextValue());
    const auto& own = mesh_.owner();
    const auto& a = geo_.deltaCoeffs();
    forEachConditionFace(U_, [&](const BoundaryCondition& bc, Label i, Label f) {
        for (int c : components_)
            rhsU_(own[f], c) += 0.5 * nu * a[f] * bc.valueFraction()(i, c) * bc.refValue()(i, c);
    });

    ScopedTimer t(timers_["momentum solve"]);
    for (std::size_t g = 0; g < componentGroups_.size(); ++g) {
        const auto& comps = componentGroups_[g];
        Eigen::MatrixXd& B = groupRhs_[g];
        Eigen::MatrixXd& X = groupSolution_[g];
        for (std::size_t j = 0; j < comps.size(); ++j) {
            B.col(j) = rhsU_.col(comps[j]);
            X.col(j) = U_.cells().col(comps[j]);
        }
        if (settings_.semiImplicitConvection) {
            const SparseMatrix& base = velocityBase_[g];
            if (velocityMatrix_.nonZeros() != base.nonZeros())
                velocityMatrix_ = base; // the pattern, once
            const Eigen::Index nnz = base.nonZeros();
            Eigen::Map<Eigen::VectorXd>(velocityMatrix_.valuePtr(), nnz) =
                Eigen::Map<const Eigen::VectorXd>(base.valuePtr(), nnz) + convectionValues_;
            velocitySolvers_[g]->setMatrix(velocityMatrix_);
        }
        velocitySolvers_[g]->solve(B, X);
        for (std::size_t j = 0; j < comps.size(); ++j)
            Ustar_.col(comps[j]) = X.col(j);
    }
}

void IncompressibleFlow::updateFluxQuadrature() {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& C = mesh_.cellCentres();
    const auto& Xf = mesh_.faceCentres();
    const auto& S = mesh_.faceAreas();
    const auto& w = geo_.weights();
    quadraticFit_->hessians(U_, hessianU_);
    for (Label f = 0; f < mesh_.nInternalFaces(); ++f) {
        const Label P = own[f], N = nei[f];
        const double wf = w[f];
        const Vector d = C[N] - C[P], skew = Xf[f] - (wf * C[P] + (1.0 - wf) * C[N]);
        const SymmetricMatrix& J = faceMoment_[f];
        double q = 0.0;
        for (int k : components_) {
            const SymmetricMatrix H = wf * hessianU_.block<1, 6>(P, 6 * k).transpose() +
                                      (1.0 - wf) * hessianU_.block<1, 6>(N, 6 * k).transpose();
            // H:J and dᵀHd with the off-diagonal entries (xy, xz, yz) counted twice
            const double HJ =
                H[0] * J[0] + H[3] * J[3] + H[5] * J[5] + 2.0 * (H[1] * J[1] + H[2] * J[2] + H[4] * J[4]);
            const double dHd = H[0] * d.x() * d.x() + H[3] * d.y() * d.y() + H[5] * d.z() * d.z() +
                               2.0 * (H[1] * d.x() * d.y() + H[2] * d.x() * d.z() + H[4] * d.y() * d.z());
            double gradSkew = 0.0;
            for (int e = 0; e < 3; ++e)
                gradSkew += (wf * gradU_(P, 3 * k + e) + (1.0 - wf) * gradU_(N, 3 * k + e)) * skew[e];
            q += S[f][k] * (0.5 * HJ - 0.5 * wf * (1.0 - wf) * dHd + gradSkew);
        }
        fluxQuadrature_[f] = q;
    }
}

void IncompressibleFlow::computePredictedFluxes(bool withMemory) {
    ScopedTimer t(timers_["fluxes"]);
    const auto& own = mesh_.owner();
    const Label nI = mesh_.nInternalFaces();
    const auto& S = mesh_.faceAreas();
    const auto& w = geo_.weights();
    const double dt = time_.deltaT();

    // u* on the boundary; where it is extrapolated off the face normal, along t with ∇uⁿ for ∇u*
    // (they differ by O(Δt) in a term of O(h)): copying u*_P instead puts an O(h) error into the
    // outlet fluxes, and the solution is first order.
    const CellGradients* skewGradient = skewedVelocityBoundary_ ? &gradU_ : nullptr;
    for (Label pi = 0; pi < static_cast<Label>(mesh_.patches().size()); ++pi)
        if (const BoundaryCondition* bc = U_.condition(pi))
            bc->evaluate(Ustar_, UstarB_.middleRows(bc->patch().start - nI, bc->size()), skewGradient);

    if (quadraticFit_)
        updateFluxQuadrature();
    const double* quadrature = quadraticFit_ ? fluxQuadrature_.data() : nullptr;

    divStar_.setZero();
    // Rhie–Chow: the face flux of u* with the cell pressure gradient swapped for the compact face one,
    // and the memory of the old face flux,  φ* = ū*_f·S + c_f (φⁿ − ūⁿ_f·S) + D_f RC_f(pⁿ⁻½)  (see the
    // header).
    const int nc = static_cast<int>(components_.size());
    const double* uStar[3];
    const double* uOld[3];
    int comps[3];
    for (int i = 0; i < nc; ++i) {
        comps[i] = components_[i];
        uStar[i] = Ustar_.col(comps[i]).data();
        uOld[i] = U_.cells().col(comps[i]).data();
    }
    const bool consistent = consistent_;
    if (consistent)
        updateCellTimeScales();
    const double memory = withMemory ? 1.0 : 0.0;
    const double* tauCell = cellTimeScale_.data();
    const double* force = cellPressureGradient().data(); // row-major, 3 per cell
    accumulateFaceSums<1>(mesh_, {divStar_.data()}, {-1.0}, [&](Label f, Label P, Label N, double* v) {
        const double wf = w[f];
        const Vector& Sf = S[f];
        double uS = 0.0, uSOld = 0.0, gS = 0.0;
        for (int i = 0; i < nc; ++i) {
            const int k = comps[i];
            uS += (wf * uStar[i][P] + (1.0 - wf) * uStar[i][N]) * Sf[k];
            uSOld += (wf * uOld[i][P] + (1.0 - wf) * uOld[i][N]) * Sf[k];
            gS += (wf * force[3 * P + k] + (1.0 - wf) * force[3 * N + k]) * Sf[k];
        }
        // The memory relaxes as dm/dt = RC − m/τ, by the trapezoidal rule (second order in time):
        // m ← c m + D RC,  c = (2τ − Δt)/(2τ + Δt),  D = 2τΔt/(2τ + Δt);  steady m = D RC/(1 − c) = τ RC.
        double c = 0.0, D = dt;
        if (consistent) {
            const double tau2 = 2.0 * (wf * tauCell[P] + (1.0 - wf) * tauCell[N]), inv = 1.0 / (tau2 + dt);
            c = memory * (tau2 - dt) * inv;
            D = tau2 * dt * inv;
        }
        const double q = quadrature ? quadrature[f] : 0.0;
        phiStar_[f] = v[0] = uS + q + c * (phi_[f] - uSOld - q) + D * (gS - pressureFaceGradient_[f]);
    });
    for (const auto& b : geo_.activeBoundaryFaces()) {
        const Label f = b.face, P = own[f];
        double uS = 0.0;
        for (int c : components_)
            uS += UstarB_(f - nI, c) * S[f][c];
        if (pressureFixedPatch_[b.patch]) {
            double gS = 0.0;
            for (int k : components_)
                gS += force[3 * P + k] * S[f][k];
            // No memory on boundary faces (as OpenFOAM's ddtCorr): it spoils skewed outlets (prisms); the
            // Δt here reaches the steady state only through RC at the outlet, zero where p is linear there.
            phiStar_[f] = uS + dt * (gS - pressureFaceGradient_[f]);
        } else {
            phiStar_[f] = uS; // velocity prescribed: the flux is final
        }
    }
    for (const auto& b : geo_.activeBoundaryFaces())
        divStar_[own[b.face]] += phiStar_[b.face];
}

void IncompressibleFlow::addNonOrthogonalPart(Eigen::VectorXd& rhs, const CellGradients& grad) const {
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& k = geo_.nonOrthCorrection();
    for (const Label f : geo_.nonOrthogonalFaces()) {
        const double kg = nonOrthFlux(f, grad, 0);
        rhs[own[f]] += kg;
        rhs[nei[f]] -= kg;
    }
    for (const auto& b : geo_.activeBoundaryFaces())
        if (pressureFixedPatch_[b.patch])
            for (int c : components_)
                rhs[own[b.face]] += k[b.face][c] * grad(own[b.face], c);
}

void IncompressibleFlow::solvePressureCorrection(bool predictNonOrthogonal) {
    ScopedTimer t(timers_["pressure solve"]);
    const double dt = time_.deltaT();
    const int nCorr = geo_.isOrthogonal() ? 0 : settings_.nNonOrthogonalCorrectors;

    // A δp = −∇·φ*/Δt, the compact part first; then each corrector adds Σ_f k_f·(∇δp)_f of the
    // latest δp (deferred correction of the non-orthogonal part).  With correctors (consistent
    // fluxes) the first solve starts from the previous step's δp (still in dp_) instead of none:
    // the k_f·∇δp the fluxes end with is then O(Δt²) from the converged one, and the run second order
    // in time; without correctors it lags by a step (first order).  Without correctors that start is
    // unstable on gridII's 42° faces (the deferred correction converges there with alternating sign).
    const bool predict = predictNonOrthogonal && previousIncrement_ && nCorr > 0 && consistent_;
    rhsP_ = -divStar_ / dt;
    if (predict) {
        gradientDp_->evaluate(dp_, gradDp_);
        addNonOrthogonalPart(rhsP_, gradDp_);
    }
    pressureSolver_->solve(rhsP_, dp_.cells());
    correctedNonOrth_ = predict || nCorr > 0;
    for (int corr = 0; corr < nCorr; ++corr) {
        gradientDp_->evaluate(dp_, gradDp_);
        rhsP_ = -divStar_ / dt;
        addNonOrthogonalPart(rhsP_, gradDp_);
        pressureSolver_->solve(rhsP_, dp_.cells());
    }
}

void IncompressibleFlow::correct(bool updatePressure) {
    ScopedTimer t(timers_["correct"]);
    const double dt = time_.deltaT();
    const auto& own = mesh_.owner();
    const Eigen::MatrixXd& dp = dp_.cells();

    dp_.evaluateBoundary();
    // G_f with exactly the k_f·∇δp of the last solve; the new fluxes, and per cell Σ|φ| and Σφ for
    // checkDivergence() in the same pass.
    faceNormalGradient(dp_, correctedNonOrth_ ? &gradDp_ : nullptr, faceCorrection_);
    sumAbsPhi_.setZero(mesh_.nCells());
    netPhi_.setZero(mesh_.nCells());
    accumulateFaceSums<2>(mesh_, {sumAbsPhi_.data(), netPhi_.data()}, {1.0, -1.0},
                          [&](Label f, Label, Label, double* v) {
                              phi_[f] = phiStar_[f] - dt * faceCorrection_[f];
                              v[0] = std::abs(phi_[f]);
                              v[1] = phi_[f];
                          });
    for (const auto& b : geo_.activeBoundaryFaces()) {
        const Label f = b.face, P = own[f];
        phi_[f] = phiStar_[f] - dt * faceCorrection_[f];
        sumAbsPhi_[P] += std::abs(phi_[f]);
        netPhi_[P] += phi_[f];
    }
    fluxSumsCurrent_ = true; // updateCellTimeScales() sums the same way when they are not
    reconstruction_.reconstruct(faceCorrection_, cellCorrection_);
    double change = 0.0, magnitude = 0.0; // max |uⁿ⁺¹ − uⁿ| and max |uⁿ⁺¹|, per component
    for (int c : components_)
        for (Label P = 0; P < mesh_.nCells(); ++P) {
            const double u = Ustar_(P, c) - dt * cellCorrection_(P, c);
            change = std::max(change, std::abs(u - U_.cells()(P, c)));
            magnitude = std::max(magnitude, std::abs(u));
            U_.cells()(P, c) = u;
        }
    report_.velocityRate = magnitude > 0.0 ? change / (dt * magnitude) : 0.0;
    evaluateVelocityBoundary();

    if (updatePressure) {
        p_.cells().col(0) += dp.col(0);
        p_.updateBoundary(time_.nextValue());
        evaluatePressureBoundary();
    }
}

void IncompressibleFlow::checkDivergence() {
    const Label n = mesh_.nCells();
    const auto& V = mesh_.cellVolumes();
    const Eigen::VectorXd& sumPhi = sumAbsPhi_; // both from correct()
    const Eigen::VectorXd& net = netPhi_;
    const double dt = time_.deltaT();
    double coMax = 0.0, coSum = 0.0, contErr = 0.0;
    Label worst = 0;
    for (Label c = 0; c < n; ++c) {
        const double co = 0.5 * dt * sumPhi[c] / V[c];
        if (!(co <= coMax)) { // NaN lands here too
            coMax = co;
            worst = c;
            if (std::isnan(co))
                break;
        }
        coSum += co;
        contErr = std::max(contErr, std::abs(net[c]) * dt / V[c]);
    }
    report_.courantMax = coMax;
    report_.courantMean = coSum / n;
    report_.continuityError = contErr;

    const Vector& x = mesh_.cellCentres()[worst];
    // A non-finite U or p reaches the fluxes within the step (through u* and δp), so a finite
    // Courant number and continuity error mean finite fields: the cells are searched only then.
    const bool finite = std::isfinite(coMax) && std::isfinite(contErr);
    const bool nanU = !finite && !U_.cells().allFinite(), nanP = !finite && !p_.cells().allFinite();
    if (nanU || nanP) {
        Label bad = worst;
        for (Label c = 0; c < n; ++c)
            if (!U_.cells().row(c).allFinite() || !std::isfinite(p_.cells()(c, 0))) {
                bad = c;
                break;
            }
        const Vector& xb = mesh_.cellCentres()[bad];
        throw DivergenceError(
            fmt::format("time {:g} (step {}): {} is not a number in cell {} at ({:g} {:g} {:g})",
                        time_.value(), time_.timeIndex(), nanU ? "U" : "p", bad, xb.x(), xb.y(), xb.z()));
    }
    if (!(coMax <= settings_.maxCourant))
        throw DivergenceError(fmt::format(
            "time {:g} (step {}): Courant number {:g} in cell {} at ({:g} {:g} {:g}) "
            "exceeds maxCourant {:g}",
            time_.value(), time_.timeIndex(), coMax, worst, x.x(), x.y(), x.z(), settings_.maxCourant));
}

const StepReport& IncompressibleFlow::advance() {
    if (settings_.semiImplicitConvection)
        phiPrevious_ = phi_;
    predictVelocity();
    computePredictedFluxes(true);
    solvePressureCorrection(true);
    correct(true);
    previousIncrement_ = true;
    pressureNowCurrent_ = false;
    convOld_.swap(conv_); // conv_ is recomputed from scratch next step
    haveOld_ = true;
    if (settings_.semiImplicitConvection) {
        phiOld_.swap(phiPrevious_);
        haveOldFlux_ = true;
    }
    time_.increment();
    {
        ScopedTimer t(timers_["checks"]);
        checkDivergence();
    }
    return report_;
}

void IncompressibleFlow::initialiseFluxes() {
    U_.updateBoundary(time_.value());
    evaluateVelocityBoundary(); // U may have been set since setTime
    Ustar_ = U_.cells();
    gradP_.setZero(mesh_.nCells(), 3); // project without pressure smoothing
    pressureForce_.setZero(mesh_.nCells(), 3);
    pressureFaceGradient_.setZero(mesh_.nFaces());
    const Eigen::MatrixXd pSave = p_.cells();
    p_.cells().setZero();
    p_.boundary().setZero();
    // None of the three reads the clock (correct(false) leaves p and its conditions alone).
    computePredictedFluxes(false);
    solvePressureCorrection(false);
    correct(false);
    previousIncrement_ = false; // that δp projected a field, it is no pressure increment
    pressureNowCurrent_ = false;
    p_.cells() = pSave;
    evaluatePressureBoundary(); // its boundary values and gradP_, zeroed for the projection
}

FlowState IncompressibleFlow::saveState() const {
    return FlowState{U_.cells(),         U_.boundary(), p_.cells(),       p_.boundary(), phi_,   convOld_,
                     haveOld_,           phiOld_,       haveOldFlux_,     gradU_,        gradP_, dp_.cells(),
                     previousIncrement_, time_.value(), time_.timeIndex()};
}

void IncompressibleFlow::restoreState(const FlowState& s) {
    if (s.Ucells.rows() != mesh_.nCells() || s.phi.size() != mesh_.nFaces())
        throw Error("restoreState: the state belongs to another mesh");
    U_.cells() = s.Ucells;
    U_.boundary() = s.Uboundary;
    p_.cells() = s.pCells;
    p_.boundary() = s.pBoundary;
    phi_ = s.phi;
    convOld_ = s.convOld;
    haveOld_ = s.haveOld;
    haveOldFlux_ = s.haveOldFlux && s.phiOld.size() == mesh_.nFaces();
    if (haveOldFlux_)
        phiOld_ = s.phiOld;
    gradU_ = s.gradU;
    gradP_ = s.gradP;
    updatePressureForce();
    previousIncrement_ = s.havePressureIncrement && s.pressureIncrement.rows() == mesh_.nCells();
    if (previousIncrement_) {
        dp_.cells() = s.pressureIncrement;
        dp_.evaluateBoundary();
    }
    pressureNowCurrent_ = false;
    time_.setTime(s.time, s.timeIndex);
    fluxSumsCurrent_ = false;
}

} // namespace dfdrl
