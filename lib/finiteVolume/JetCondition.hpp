#pragma once
// Synthetic-jet velocity condition on an arc of the cylinder wall (paper §3.2, Fig. 2; R19).
//
// A fixedValue-like condition (w = 1) whose face velocity is normal to the wall:
//
//     u_f = −sign · A · k · g(θ_f) · n_f,        n_f = S_f / |S_f|  (out of the domain, i.e. into
//                                                the cylinder; −n_f points into the fluid)
//
// with the profile across the arc, θ the paper azimuth (mesh/Azimuth.hpp), θ₀ the arc centre
// and ω its opening angle, both taken from the patch's own face vertices:
//
//     parabolic (default; the paper's text):    g(θ) = 1 − ((θ − θ₀)/(ω/2))²
//     cosine    (R19, DRLinFluids):             g(θ) = cos(π (θ − θ₀)/ω)
//
// Both are 1 at the centre and 0 at the arc ends.  A is the amplitude, set from outside through
// the ControlledCondition interface (fields/ControlledCondition.hpp): V_max, the wall-normal
// velocity at the arc centre of the continuous profile [m/s].  Positive A with sign = +1 blows
// (fluid leaves the cylinder).
//
// Exact flow rate.  The continuous profile carries, per unit depth,
//     Q_ref = A · c_g · D_jet,    D_jet = R ω (arc length, ω in radians),
//     c_g = ∫_{-1/2}^{1/2} g = 2/3 (parabolic), 2/π (cosine).
// The midpoint rule over a few faces misses this by a few per cent, so the factor k rescales the
// faces to carry it exactly:  k = c_g D_jet d / Σ_f g(θ_f) |S_f|,  d the patch depth (z extent).
// The discrete blowing flux is then  Q_i d = Σ_f (−u_f · S_f) = sign_i · A · c_g · D_jet · d,
// so two jets on arcs of equal length with opposite signs (the synthetic pair, jet2 = −jet1)
// cancel to round-off on any mesh, whatever their face areas.  (D_jet and d are measured from
// the vertices and rounded to 10 significant digits, so that mirrored arcs, whose vertices
// agree only to round-off, get bit-identical reference flow rates.)
//
// Normalised flow rate (paper §3.2, its definition of Q*_i):  Q* = U_jet D_jet / (Ū D) = Q / (Ū D), with
// U_jet = Q / D_jet the mean jet velocity.  For the parabolic profile Q* = (2/3) A R ω / (Ū D):
// the paper's case (R = 0.05, D = 0.1, ω = 10°, Ū = 1) gives Q* = 0.0582 A, so |Q*| ≤ 0.2 is
// |A| ≤ 3.44 m/s.
//
// Usage (0/U):
//     jet1
//     {
//         type            syntheticJet;
//         profile         parabolic;       // parabolic | cosine            (default parabolic)
//         centre          (0.2 0.2 0);     // cylinder centre [m]           (required)
//         sign            1;               // +1 or −1; jet2 has the other  (required)
//         signal          jet;             // control signal name            (default jet)
//         amplitude       0;               // V_max [m/s]; written with each time for restarts (default 0)
//     }
// The arc's ends must be points on a circle about `centre` (an InputError otherwise).
#include <memory>
#include <string>

#include "fields/ControlledCondition.hpp"
#include "fields/VolField.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl {

enum class JetProfile { parabolic, cosine };

/// "parabolic" / "cosine".
std::string toString(JetProfile profile);
/// The profile named `name`; InputError listing the valid names otherwise.
JetProfile jetProfileFromString(const std::string& name);
/// g(s) at s = (θ − θ₀)/ω ∈ [−1/2, 1/2]: 1 at the centre, 0 at the ends.
double jetProfileShape(JetProfile profile, double s);
/// c_g = ∫_{−1/2}^{1/2} g(s) ds: 2/3 (parabolic), 2/π (cosine).
double jetProfileMean(JetProfile profile);

struct JetConditionSettings {
    JetProfile profile = JetProfile::parabolic;
    Vector centre = Vector::Zero(); // cylinder centre (z ignored)
    int sign = 1;                   // +1 or −1
    std::string signal = "jet";
    double amplitude = 0.0; // V_max [m/s]
};

class JetCondition : public BoundaryCondition, public ControlledCondition {
public:
    /// Throws InputError if sign is not ±1, or the patch is not an arc of a circle about the centre.
    JetCondition(const PolyMesh& mesh, Label patch, const JetConditionSettings& settings);

    std::string type() const override { return "syntheticJet"; }
    std::vector<std::pair<std::string, std::string>> entries() const override;

    const std::string& signalName() const override { return settings_.signal; }
    void setControl(double amplitude) override;
    double control() const override { return settings_.amplitude; }
    /// {"Qstar", Q*}: the normalised flow rate of the current face velocities (below).
    ControlReport report(double meanVelocity, double diameter) const override;

    const JetConditionSettings& settings() const { return settings_; }
    /// Arc centre θ₀ and width ω in paper azimuth [deg]; radius R [m]; depth d (z extent) [m].
    double arcCentre() const { return theta0_; }
    double arcWidth() const { return omega_; }
    double radius() const { return radius_; }
    double depth() const { return depth_; }
    /// D_jet = R ω [m], rounded to 10 significant digits so that mirrored arcs agree exactly.
    double arcLength() const { return arcLength_; }
    /// Q per unit depth that the amplitude prescribes: sign · A · c_g · D_jet [m²/s].
    double targetFlowRate() const;

private:
    void applyAmplitude();

    JetConditionSettings settings_;
    double theta0_ = 0.0;
    double omega_ = 0.0;        // [deg]
    double omegaRadians_ = 0.0; // the same in radians, as measured (not converted back and forth)
    double radius_ = 0.0;
    double depth_ = 0.0;
    double arcLength_ = 0.0;
    Eigen::MatrixXd unitVelocity_; // face velocities for sign · A = 1 (rows: faces)
};

/// Builds a syntheticJet condition from a patch entry (keys above); errors name file:line:key.
std::unique_ptr<BoundaryCondition> readJetCondition(const PolyMesh& mesh, Label patch, int nComponents,
                                                    const foam::Dict& dict);

/// The flow rate per unit depth blown into the fluid through `patch` by the boundary face
/// velocities `faceVelocity` (one row per patch face):  Q = Σ_f (−u_f · S_f) / d  [m²/s],
/// d the patch depth (z extent of its vertices).  Negative = suction.
double jetFlowRate(const PolyMesh& mesh, Label patch, const Eigen::MatrixXd& faceVelocity);
/// Q* = Q / (Ū D) (paper §3.2) of a jet's current face velocities, Ū the mean inflow
/// velocity and D the cylinder diameter.
double normalisedFlowRate(const JetCondition& jet, double meanVelocity, double diameter);

} // namespace dfdrl
