#include "postProcessing/ForceCoeffs.hpp"

namespace dfdrl {

ForceCoeffsSettings ForceCoeffsSettings::read(const Dictionary& d) {
    ForceCoeffsSettings s;
    s.patches = d.get<std::vector<std::string>>("patches");
    s.rho = d.getInRangeOr("rho", 1.0, 1e-300, 1e300);
    s.magUInf = d.getInRange("magUInf", 1e-300, 1e300);
    s.lRef = d.getInRange("lRef", 1e-300, 1e300);
    s.Aref = d.getInRange("Aref", 1e-300, 1e300);
    s.dragDir = d.getOr<Vector>("dragDir", s.dragDir).normalized();
    s.liftDir = d.getOr<Vector>("liftDir", s.liftDir).normalized();
    return s;
}

std::vector<Label> forcePatchIds(const PolyMesh& mesh, const std::vector<std::string>& names,
                                 const std::string& fn) {
    std::vector<Label> ids;
    for (const std::string& n : names) {
        const Label id = mesh.findPatch(n);
        if (id < 0)
            throw InputError(fmt::format("function '{}': the mesh has no patch '{}'", fn, n));
        ids.push_back(id);
    }
    return ids;
}

ForceCoefficients computeForceCoefficients(const FlowView& flow, const std::vector<Label>& patches,
                                           const ForceCoeffsSettings& s) {
    const PolyMesh& mesh = flow.mesh;
    const Label nI = mesh.nInternalFaces();
    const auto& S = mesh.faceAreas();
    const auto& Cf = mesh.faceCentres();
    const auto& C = mesh.cellCentres();
    Vector Fp = Vector::Zero(), Fv = Vector::Zero();
    for (Label pi : patches) {
        const Patch& patch = mesh.patches()[pi];
        for (Label f = patch.start; f < patch.end(); ++f) {
            const Label P = mesh.owner()[f];
            Fp += flow.p.boundary()(f - nI, 0) * S[f];
            // wall shear: ρν (u_P − u_f) / Δn per unit area, Δn the cell centre's wall distance
            const double dn = S[f].normalized().dot(Cf[f] - C[P]);
            const Vector du = flow.U.cells().row(P).transpose() - flow.U.boundary().row(f - nI).transpose();
            Fv += flow.nu * du * (S[f].norm() / dn);
        }
    }
    Fp *= s.rho;
    Fv *= s.rho;
    const double q = 0.5 * s.rho * s.magUInf * s.magUInf * s.Aref;
    ForceCoefficients c;
    c.CdPressure = Fp.dot(s.dragDir) / q;
    c.CdViscous = Fv.dot(s.dragDir) / q;
    c.ClPressure = Fp.dot(s.liftDir) / q;
    c.ClViscous = Fv.dot(s.liftDir) / q;
    c.Cd = c.CdPressure + c.CdViscous;
    c.Cl = c.ClPressure + c.ClViscous;
    return c;
}

const std::vector<std::string>& forceCoefficientColumns() {
    static const std::vector<std::string> columns{"Cd", "Cl", "Cd_p", "Cd_v", "Cl_p", "Cl_v"};
    return columns;
}

namespace {

/// The controlled conditions of U with their patch names, in patch order.
std::vector<std::pair<std::string, const ControlledCondition*>> controlledPatches(const VolField* U) {
    std::vector<std::pair<std::string, const ControlledCondition*>> controlled;
    if (U)
        for (Label p = 0; p < static_cast<Label>(U->mesh().patches().size()); ++p)
            if (const auto* c = dynamic_cast<const ControlledCondition*>(U->condition(p)))
                controlled.emplace_back(U->mesh().patches()[p].name, c);
    return controlled;
}

std::vector<std::string>
columnNames(const std::vector<std::pair<std::string, const ControlledCondition*>>& controlled,
            const ForceCoeffsSettings& s) {
    std::vector<std::string> names{"Time"};
    names.insert(names.end(), forceCoefficientColumns().begin(), forceCoefficientColumns().end());
    for (const auto& [patch, c] : controlled)
        names.push_back(c->report(s.magUInf, s.lRef).name + "_" + patch);
    return names;
}

} // namespace

ForceCoeffs::ForceCoeffs(const std::string& name, const ForceCoeffsSettings& settings,
                         const FunctionObjectContext& ctx)
    : FunctionObject(name), settings_(settings), patchIds_(forcePatchIds(ctx.mesh, settings.patches, name)),
      controlled_(controlledPatches(ctx.U)),
      file_(ctx.outputDir / "coefficient.dat",
            {"Force coefficients", fmt::format("patches : ({})", fmt::join(settings.patches, " ")),
             fmt::format("dragDir : ({} {} {})", settings.dragDir.x(), settings.dragDir.y(),
                         settings.dragDir.z()),
             fmt::format("liftDir : ({} {} {})", settings.liftDir.x(), settings.liftDir.y(),
                         settings.liftDir.z()),
             fmt::format("magUInf : {}", settings.magUInf), fmt::format("lRef    : {}", settings.lRef),
             fmt::format("Aref    : {}", settings.Aref), fmt::format("rho     : {}", settings.rho), ""},
            columnNames(controlled_, settings)) {}

void ForceCoeffs::execute(const FlowView& flow) {
    latest_ = computeForceCoefficients(flow, patchIds_, settings_);
    std::vector<double> row{latest_.Cd,        latest_.Cl,         latest_.CdPressure,
                            latest_.CdViscous, latest_.ClPressure, latest_.ClViscous};
    for (const auto& [patch, c] : controlled_)
        row.push_back(c->report(settings_.magUInf, settings_.lRef).value);
    file_.writeRow(flow.time, row);
}

} // namespace dfdrl
