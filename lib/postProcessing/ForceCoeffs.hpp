#pragma once
// Force coefficients on a set of patches (paper eq. 3.5–3.7):
//     F = Σ_f [ p_f S_f − ρ ν a_f (u_f − u_P) |S_f|·... ]  (pressure and viscous parts),
//     C_D = F·e_drag / (½ ρ U∞² A_ref),   C_L = F·e_lift / (½ ρ U∞² A_ref).
// The viscous part is the wall shear stress ρν ∂u/∂n from the compact normal gradient.
//
//   forceCoeffs:
//     type: forceCoeffs
//     patches: [cylinder, jet1, jet2]   # patches whose forces are summed
//     rho: 1                           # density [kg/m³] (the solver's p is kinematic)
//     magUInf: 1                       # reference speed U∞ [m/s] (the mean inlet velocity)
//     lRef: 0.1                        # reference length (the diameter) [m]
//     Aref: 0.001                      # reference area (D × thickness in 2D) [m²]
//     dragDir: [1, 0, 0]
//     liftDir: [0, 1, 0]
// Output: postProcessing/forceCoeffs/<startTime>/coefficient.dat with the columns
//     Time Cd Cl Cd_p Cd_v Cl_p Cl_v [<quantity>_<patch> ...]
// with, for every controlled patch of U (fields/ControlledCondition.hpp), in patch order, what it
// reports at the same time: Qstar_jet1 for a syntheticJet patch jet1 (its normalised flow rate
// Q* = Q / (U∞ lRef), paper §3.2), omega_cylinder for a rotatingWallVelocity patch cylinder.
#include <optional>

#include "fields/ControlledCondition.hpp"
#include "postProcessing/FunctionObject.hpp"

namespace dfdrl {

struct ForceCoefficients {
    double Cd = 0, Cl = 0, CdPressure = 0, CdViscous = 0, ClPressure = 0, ClViscous = 0;
};

struct ForceCoeffsSettings {
    std::vector<std::string> patches;
    double rho = 1.0, magUInf = 1.0, lRef = 1.0, Aref = 1.0;
    Vector dragDir{1, 0, 0}, liftDir{0, 1, 0};

    static ForceCoeffsSettings read(const Dictionary& d);
};

/// The columns after Time that every coefficient.dat has: Cd Cl Cd_p Cd_v Cl_p Cl_v.
const std::vector<std::string>& forceCoefficientColumns();

/// The indices of the patches `names`; an InputError naming function `function` for a patch the mesh lacks.
std::vector<Label> forcePatchIds(const PolyMesh& mesh, const std::vector<std::string>& names,
                                 const std::string& function);

/// The coefficients of the current flow (no output); used by the function object and the RL plant.
ForceCoefficients computeForceCoefficients(const FlowView& flow, const std::vector<Label>& patches,
                                           const ForceCoeffsSettings& settings);

class ForceCoeffs : public FunctionObject {
public:
    ForceCoeffs(const std::string& name, const ForceCoeffsSettings& settings,
                const FunctionObjectContext& ctx);
    void execute(const FlowView& flow) override;
    /// The coefficients computed by the last execute().
    const ForceCoefficients& latest() const { return latest_; }
    const ForceCoeffsSettings& settings() const { return settings_; }

private:
    ForceCoeffsSettings settings_;
    std::vector<Label> patchIds_;
    std::vector<std::pair<std::string, const ControlledCondition*>> controlled_; // patch name, condition
    DatFile file_;
    ForceCoefficients latest_;
};

} // namespace dfdrl
