#include "run/FlowCase.hpp"

#include <utility>

#include "core/Libraries.hpp"
#include "core/Log.hpp"
#include "finiteVolume/FieldIO.hpp"
#include "io/Dictionary.hpp"
#include "linalg/LinearSolver.hpp"
#include "mesh/PolyMeshIO.hpp"
#include "run/PlantRecord.hpp"

namespace dfdrl {

namespace {

const foam::Dimensions convectionDims{0, 4, -2, 0, 0, 0, 0}; // Σ φ u over a cell

LinearSolverSettings readLinearSolver(const Dictionary& d) {
    LinearSolverSettings s;
    s.solver = d.getChoice("solver", linearSolvers().names());
    s.ordering = d.getChoiceOr("ordering", s.ordering, {"amd", "nesdis", "natural"});
    s.dropTolerance = d.getOr<double>("dropTolerance", s.dropTolerance);
    s.tolerance = d.getOr<double>("tolerance", s.tolerance);
    s.maxIterations = d.getOr<int>("maxIterations", s.maxIterations);
    return s;
}

IncompressibleFlowSettings readFlowSettings(const CaseDirectory& cd) {
    IncompressibleFlowSettings s;
    const Dictionary transport = Dictionary::readFile(cd.constant("transportProperties"));
    s.nu = transport.getInRange("nu", 0.0, 1e300);
    transport.checkAllRead();

    const Dictionary schemes = Dictionary::readFile(cd.system("fvSchemes"));
    const Dictionary grad = schemes.subDict("gradSchemes");
    s.gradient = gradientSchemeFromName(grad.getChoice("default", {"leastSquares", "Gauss linear"}));
    const Dictionary div = schemes.subDict("divSchemes");
    try {
        s.convection = ConvectionScheme::parse(div.get<std::string>("div(phi,U)"));
    } catch (const InputError& e) {
        throw div.error("div(phi,U)", e.what());
    }
    schemes.checkAllRead();

    const Dictionary solution = Dictionary::readFile(cd.system("fvSolution"));
    const Dictionary solvers = solution.subDict("solvers");
    s.pressureSolver = readLinearSolver(solvers.subDict("p"));
    s.velocitySolver = readLinearSolver(solvers.subDict("U"));
    const Dictionary projection = solution.subDict("projection");
    s.nNonOrthogonalCorrectors =
        projection.getOr<int>("nNonOrthogonalCorrectors", s.nNonOrthogonalCorrectors);
    s.fluxInterpolation =
        projection.getChoiceOr("fluxInterpolation", s.fluxInterpolation, {"consistent", "timeStepScaled"});
    if (s.fluxInterpolation != "consistent" && projection.has("rhieChowScale"))
        throw projection.error("rhieChowScale",
                               "scales the smoothing of `fluxInterpolation: consistent` only");
    s.rhieChowScale = projection.getInRangeOr("rhieChowScale", s.rhieChowScale, 1e-300, 1e300);
    s.faceVelocity = projection.getChoiceOr("faceVelocity", s.faceVelocity, {"linear", "quadratic"});
    s.semiImplicitConvection = projection.getChoiceOr("convection", std::string("explicit"),
                                                      {"explicit", "semiImplicit"}) == "semiImplicit";
    if (s.semiImplicitConvection &&
        !linearSolvers().create(s.velocitySolver.solver, {}, s.velocitySolver)->acceptsNonSymmetric())
        throw solvers.subDict("U").error(
            "solver",
            fmt::format("'{}' solves symmetric matrices only; `projection.convection: semiImplicit` makes "
                        "the velocity matrix non-symmetric (use biCGStab)",
                        s.velocitySolver.solver));
    s.maxCourant = projection.getInRangeOr("maxCourant", s.maxCourant, 1e-300, 1e300);
    s.pRefCell = projection.getOr<int>("pRefCell", s.pRefCell);
    s.pRefValue = projection.getOr<double>("pRefValue", s.pRefValue);
    solution.checkAllRead();
    return s;
}

} // namespace

FlowCase::FlowCase(const std::filesystem::path& dir, const FlowCaseOptions& options) : case_(dir) {
    const Dictionary controlDict = Dictionary::readFile(case_.system("controlDict"));
    // The case's own libraries (OpenFOAM's `libs`), before anything is chosen by name: what they
    // register (boundary conditions, function objects, controllers) is then selectable like the rest.
    if (controlDict.has("libs"))
        for (const std::string& library : controlDict.get<std::vector<std::string>>("libs"))
            loadLibrary(library, controlDict.location("libs"));
    time_ = std::make_unique<Time>(Time::read(controlDict));
    const IncompressibleFlowSettings settings = readFlowSettings(case_);

    mesh_ = std::make_unique<PolyMesh>(readPolyMesh(case_.polyMesh()));
    startTime_ = options.startTime                    ? *options.startTime
                 : time_->startFrom() == "latestTime" ? case_.latestTime()
                                                      : time_->startTime();
    time_->checkTimePrecision(startTime_);
    const std::string timeName = time_->timeName(startTime_);
    const std::filesystem::path timeDir = case_.root() / timeName;
    if (!std::filesystem::is_directory(timeDir))
        throw IOError(fmt::format("start time folder '{}' does not exist", timeDir.string()));
    VolField U = readVolField(timeDir / "U", "U", *mesh_, 3, velocityDimensions);
    VolField p = readVolField(timeDir / "p", "p", *mesh_, 1, kinematicPressureDimensions);
    flow_ = std::make_unique<IncompressibleFlow>(*mesh_, *time_, std::move(U), std::move(p), settings);
    if (options.requireOwnPlant)
        checkStateBelongsToPlant(
            case_.root(),
            options.plantReference.value_or(case_.root() / time_->timeName(case_.times().front())), timeDir,
            *flow_);
    time_->checkStepCount(startTime_);
    flow_->setTime(startTime_, time_->nearestIndex(startTime_));
    const bool hasPhi = std::filesystem::exists(timeDir / "phi");
    const bool hasConvectionFile = std::filesystem::exists(timeDir / "convectionU_0");
    // The earliest folder (0/) holds the initial U and p only; a later one is a written time, which
    // continues bit for bit only with the fluxes and the old convection term written beside them.
    if (startTime_ != case_.times().front() && !(hasPhi && hasConvectionFile))
        log::warning(
            "{} lacks {}: the run continues from it, but not bit for bit as the run that wrote it would "
            "have (the first step {})",
            timeDir.string(),
            hasPhi              ? "convectionU_0"
            : hasConvectionFile ? "phi"
                                : "phi and convectionU_0",
            hasPhi ? "starts the convection term afresh" : "recomputes the fluxes from U");
    // convectionU_0 is C(uⁿ⁻¹) of explicit convection and E(φⁿ⁻¹, uⁿ⁻¹) of semi-implicit convection, which
    // writes phi_0 beside it: a folder of the other kind starts the convection term afresh.
    const bool semiImplicit = settings.semiImplicitConvection;
    const bool hasOldFlux = std::filesystem::exists(timeDir / "phi_0");
    const bool hasConvection = hasConvectionFile && hasOldFlux == semiImplicit;
    if (hasConvectionFile && hasOldFlux != semiImplicit)
        log::warning(
            "{} was written with {} convection and this run takes it {} (projection.convection): the "
            "first step starts the convection term afresh",
            timeDir.string(), hasOldFlux ? "semi-implicit" : "explicit",
            semiImplicit ? "semi-implicitly" : "explicitly");
    if (hasPhi) {
        flow_->phi() = readFaceFlux(*mesh_, timeDir / "phi");
        if (hasConvection)
            flow_->setOldConvection(
                readCellField(timeDir / "convectionU_0", "convectionU_0", *mesh_, 3, convectionDims));
        if (hasConvection && semiImplicit)
            flow_->setOldFlux(readFaceFlux(*mesh_, timeDir / "phi_0"));
        if (std::filesystem::exists(timeDir / "pressureIncrement"))
            flow_->setPressureIncrement(readCellField(timeDir / "pressureIncrement", "pressureIncrement",
                                                      *mesh_, 1, kinematicPressureDimensions));
    } else {
        flow_->initialiseFluxes();
    }

    if (const auto functions = controlDict.optionalSubDict("functions")) {
        for (const std::string& name : functions->keys()) {
            checkFunctionObjectName(*functions, name);
            const Dictionary fd = functions->subDict(name);
            const std::string type = fd.get<std::string>("type");
            if (!options.functionObjects) {
                // Constructing one would open (and truncate) its output files.
                if (type == "forceCoeffs" && !forceSettings_)
                    forceSettings_.emplace(name, ForceCoeffsSettings::read(fd));
                functions->ignore(name);
                continue;
            }
            FunctionObjectContext ctx{case_.postProcessing(name, startTime_),
                                      *mesh_,
                                      case_.root(),
                                      &flow_->U(),
                                      timeDir,
                                      startTime_};
            functions_.push_back(functionObjects().create(type, fd.location("type"), name, fd, ctx));
            if (auto* fc = dynamic_cast<ForceCoeffs*>(functions_.back().get()); fc && !forces_) {
                forces_ = fc;
                forceSettings_.emplace(name, fc->settings());
            }
        }
    }
    controlDict.checkAllRead();
    if (!flow_->hasOldConvection()) // a fresh start: record the initial state too
        executeFunctionObjects();
}

void FlowCase::executeFunctionObjects() {
    const FlowView now = view();
    for (auto& f : functions_)
        f->execute(now);
    if (forces_) {
        tHist_.push_back(time_->value());
        cdHist_.push_back(forces_->latest().Cd);
        clHist_.push_back(forces_->latest().Cl);
    }
}

FlowView FlowCase::view(double time) const {
    return FlowView{*mesh_, flow_->U(), flow_->pressureAtVelocityTime(), time, flow_->settings().nu};
}

void FlowCase::advance() {
    flow_->advance();
    warnAboutExplicitCourant();
    executeFunctionObjects();
}

void FlowCase::warnAboutExplicitCourant() {
    // Adams–Bashforth with central differences has no margin on the imaginary axis: measured on gridII,
    // Re 1000 ran at a Courant number of 0.43 and diverged within a time unit of passing 0.78
    // (docs/validation.md).  Said once, before it happens, with the way out.
    constexpr double explicitLimit = 0.7;
    const double courant = flow_->lastStep().courantMax;
    if (courantWarned_ || flow_->settings().semiImplicitConvection || !(courant > explicitLimit))
        return;
    courantWarned_ = true;
    log::warning(
        "time {:g}: Courant number {:.3f} with explicit convection, which tends to diverge above about {:g}: "
        "reduce deltaT (system/controlDict) or set `projection.convection: semiImplicit` (system/fvSolution; "
        "docs/case-format.md)",
        time_->value(), courant, explicitLimit);
}

void FlowCase::writeTime() const {
    const std::string name = time_->timeName();
    const std::filesystem::path final = case_.root() / name;
    const std::filesystem::path partial = case_.root() / ("." + name + ".partial");
    std::filesystem::remove_all(partial);
    try {
        writeVolField(flow_->U(), partial / "U", name);
        writeVolField(flow_->p(), partial / "p", name);
        writeFaceFlux(*mesh_, std::as_const(*flow_).phi(), partial / "phi", name);
        writeCellField(*mesh_, "convectionU_0", flow_->oldConvection(), convectionDims,
                       partial / "convectionU_0", name);
        if (flow_->settings().semiImplicitConvection)
            writeFaceFlux(*mesh_, flow_->oldFlux(), partial / "phi_0", name, "phi_0");
        writePlantRecord(partial, *flow_);
        if (flow_
                ->hasPressureIncrement()) // the correctors' start, and the pressure the function objects read
            writeCellField(*mesh_, "pressureIncrement", flow_->pressureIncrement(),
                           kinematicPressureDimensions, partial / "pressureIncrement", name);
        for (const auto& f : functions_)
            f->write(partial, name);
    } catch (const IOError&) { // a full disk: leave no half-written folder behind
        std::error_code ignored;
        std::filesystem::remove_all(partial, ignored);
        throw;
    }
    // The folder appears complete or not at all.
    std::filesystem::remove_all(final);
    std::filesystem::rename(partial, final);
}

std::vector<std::string> FlowCase::describe() const {
    const IncompressibleFlowSettings& s = flow_->settings();
    std::vector<std::string> lines;
    lines.push_back(fmt::format("mesh        : {} cells, {} faces, {}D, max non-orthogonality {:.2f} deg",
                                mesh_->nCells(), mesh_->nFaces(), mesh_->nSolutionDimensions(),
                                flow_->geometry().maxNonOrthogonality()));
    lines.push_back(fmt::format("time        : {:g} -> {:g}, deltaT {:g} ({} steps), write every {:g}",
                                startTime_, time_->endTime(), time_->deltaT(), time_->stepsToEnd(),
                                time_->writeInterval()));
    lines.push_back(fmt::format("physics     : nu {:g}", s.nu));
    lines.push_back(
        fmt::format("schemes     : div(phi,U) {}, grad {}", s.convection.name(),
                    s.gradient == GradientScheme::leastSquares ? "leastSquares" : "Gauss linear"));
    lines.push_back(fmt::format("solvers     : {}", flow_->describeSolvers()));
    lines.push_back(fmt::format(
        "projection  : nNonOrthogonalCorrectors {}, fluxInterpolation {}{}, faceVelocity {}, "
        "convection {}, maxCourant {:g}",
        s.nNonOrthogonalCorrectors, s.fluxInterpolation,
        s.fluxInterpolation == "consistent" ? fmt::format(" (rhieChowScale {:g})", s.rhieChowScale) : "",
        s.faceVelocity, s.semiImplicitConvection ? "semiImplicit" : "explicit", s.maxCourant));
    std::vector<std::string> names;
    for (const auto& f : functions_)
        names.push_back(f->name());
    lines.push_back(
        fmt::format("functions   : {}", names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
    return lines;
}

long FlowCase::run(const std::function<void()>& beforeStep) {
    const long nSteps = time_->stepsToEnd();
    const double t0 = wallTime();
    double tReport = t0;
    long lastReported = 0;
    for (long step = 1; step <= nSteps; ++step) {
        try {
            if (beforeStep)
                beforeStep();
            advance();
        } catch (const DivergenceError&) {
            log::warning("the run diverged; the last written time folder holds the last good state");
            throw;
        }
        const bool steady = time_->isSteady(flow_->lastStep().velocityRate);
        if (time_->isWriteStep() || step == nSteps || steady)
            writeTime();
        if (steady) {
            log::info("Time = {:<10.6g} steady: max |du/dt| / max |u| = {:.3g} <= tolerance {:g}",
                      time_->value(), flow_->lastStep().velocityRate, time_->steadyTolerance());
            return step;
        }
        const int reportInterval = time_->reportInterval();
        if (step % reportInterval == 0 || step == nSteps ||
            step == 1) { // the first: the Courant number at once
            const double now = wallTime();
            const long sinceLast = step - lastReported;
            lastReported = step;
            const StepReport& r = flow_->lastStep();
            std::string forces;
            if (forces_)
                forces = fmt::format("  Cd {:.4f}  Cl {:+.4f}", forces_->latest().Cd, forces_->latest().Cl);
            log::info(
                "Time = {:<10.6g} Courant max {:.3f}  continuity {:.1e}{}  {:.3f} ms/step  ETA {:.0f} s",
                time_->value(), r.courantMax, r.continuityError, forces,
                1e3 * (now - tReport) / double(sinceLast), (now - t0) / step * (nSteps - step));
            tReport = now;
        }
    }
    return nSteps;
}

} // namespace dfdrl
