#include "finiteVolume/JetCondition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/Error.hpp"
#include "mesh/Azimuth.hpp"

namespace dfdrl {

namespace {

// The extent of the patch's vertices along z: the depth of a one-cell-thick 2D mesh.
double patchDepth(const PolyMesh& mesh, Label patch) {
    const Patch& p = mesh.patches()[patch];
    double lo = 1e300, hi = -1e300;
    for (Label f = p.start; f < p.end(); ++f)
        for (Label v : mesh.faces()[f]) {
            lo = std::min(lo, mesh.points()[v].z());
            hi = std::max(hi, mesh.points()[v].z());
        }
    return hi - lo;
}

// x rounded to `digits` significant decimal digits.  Mirrored jets measure the same arc length
// up to the round-off of their mesh vertices (gridII: 6e-15 relative), which would leave that
// much net flux; snapping the measured value to 10 digits (a change below 5e-11 relative) makes
// the pair's reference flow rates bit-identical, so the net flux is the round-off of the face
// sums alone.  (Two arcs within 1e-14 of a rounding boundary would still differ: a ~1e-5 chance.)
double roundToSignificant(double x, int digits) {
    if (x == 0.0)
        return 0.0;
    const double q = std::pow(10.0, std::floor(std::log10(std::abs(x))) - (digits - 1));
    return std::round(x / q) * q;
}

} // namespace

std::string toString(JetProfile profile) {
    return profile == JetProfile::cosine ? "cosine" : "parabolic";
}

JetProfile jetProfileFromString(const std::string& name) {
    if (name == "parabolic")
        return JetProfile::parabolic;
    if (name == "cosine")
        return JetProfile::cosine;
    throw InputError(fmt::format("unknown jet profile '{}'; valid choices are: cosine, parabolic", name));
}

double jetProfileShape(JetProfile profile, double s) {
    if (profile == JetProfile::cosine)
        return std::max(0.0, std::cos(std::numbers::pi * s));
    return std::max(0.0, 1.0 - 4.0 * s * s); // 1 − ((θ−θ₀)/(ω/2))², s = (θ−θ₀)/ω
}

double jetProfileMean(JetProfile profile) {
    return profile == JetProfile::cosine ? 2.0 / std::numbers::pi : 2.0 / 3.0;
}

JetCondition::JetCondition(const PolyMesh& mesh, Label patch, const JetConditionSettings& settings)
    : BoundaryCondition(mesh, patch, 3), settings_(settings) {
    const Patch& p = this->patch();
    if (settings_.sign != 1 && settings_.sign != -1)
        throw InputError(
            fmt::format("syntheticJet patch '{}': sign must be 1 or -1, not {}", p.name, settings_.sign));
    if (p.size == 0)
        throw InputError(fmt::format("syntheticJet patch '{}' has no faces", p.name));
    const Vector& c = settings_.centre;

    // 1. The circle: every vertex of the patch at the same distance from the centre (in x–y).
    //    A wrong `centre` or a flat patch shows here, before it can give a nonsensical arc.
    double rMin = 1e300, rMax = 0.0, rSum = 0.0;
    Label nVertices = 0;
    for (Label f = p.start; f < p.end(); ++f)
        for (Label v : mesh.faces()[f]) {
            const Vector& x = mesh.points()[v];
            const double r = std::hypot(x.x() - c.x(), x.y() - c.y());
            rMin = std::min(rMin, r);
            rMax = std::max(rMax, r);
            rSum += r;
            ++nVertices;
        }
    radius_ = rSum / static_cast<double>(nVertices);
    if (!(radius_ > 0.0) || rMax - rMin > 1e-6 * radius_)
        throw InputError(fmt::format("syntheticJet patch '{}' is not an arc of a circle about centre "
                                     "({:g} {:g} {:g}): its vertices lie {:g} to {:g} from it",
                                     p.name, c.x(), c.y(), c.z(), rMin, rMax));

    // 2. The arc θ₀ ± ω/2: the angular extent of the vertices, measured from the first face
    //    centre so that an arc across θ = 0° is not split.
    //    The offsets are angles between vectors (atan2 of cross and dot), small numbers computed
    //    to full relative precision, rather than differences of azimuths near 270°, whose
    //    round-off would make the two jets' widths, and so their flow rates, differ by 1e-14.
    const Vector ref = mesh.faceCentres()[p.start] - c;
    const double thetaRef = paperAzimuthOf(mesh.faceCentres()[p.start], c);
    auto offset = [&](const Vector& x) { // paper azimuth of x minus thetaRef [rad]; clockwise positive
        const double dx = x.x() - c.x(), dy = x.y() - c.y();
        return -std::atan2(ref.x() * dy - ref.y() * dx, ref.x() * dx + ref.y() * dy);
    };
    double dMin = 1e300, dMax = -1e300;
    for (Label f = p.start; f < p.end(); ++f)
        for (Label v : mesh.faces()[f]) {
            const double d = offset(mesh.points()[v]);
            dMin = std::min(dMin, d);
            dMax = std::max(dMax, d);
        }
    omegaRadians_ = dMax - dMin;
    omega_ = radiansToDegrees(omegaRadians_);
    const double midOffset = 0.5 * (dMin + dMax);
    theta0_ = wrapDegrees(thetaRef + radiansToDegrees(midOffset));
    if (!(omega_ > 0.0) || omega_ >= 180.0)
        throw InputError(
            fmt::format("syntheticJet patch '{}' spans {:g} degrees about ({:g} {:g} {:g}); a jet "
                        "arc must be narrower than 180 degrees",
                        p.name, omega_, c.x(), c.y(), c.z()));
    depth_ = roundToSignificant(patchDepth(mesh, patchIndex()), 10);
    arcLength_ = roundToSignificant(radius_ * omegaRadians_, 10);
    if (!(depth_ > 0.0))
        throw InputError(fmt::format("syntheticJet patch '{}' has no extent in z", p.name));

    // 3. Unit face velocities −k g(θ_f) n_f, with k making Σ (−u_f·S_f) = c_g D_jet d exactly.
    //    n_f is the wall normal in the solution plane: a 2D mesh's faces carry round-off in z,
    //    which would otherwise put a 1e-19 velocity into the empty direction.
    std::vector<Vector> n(p.size);
    Eigen::VectorXd g(p.size);
    double discrete = 0.0; // Σ g_f n_f·S_f
    for (Label i = 0; i < p.size; ++i) {
        const Vector& S = mesh.faceAreas()[p.start + i];
        n[i] = S;
        for (int d = 0; d < 3; ++d)
            if (!mesh.solutionDirections()[d])
                n[i][d] = 0.0;
        n[i].normalize();
        const double s = (offset(mesh.faceCentres()[p.start + i]) - midOffset) / omegaRadians_;
        g[i] = jetProfileShape(settings_.profile, s);
        discrete += g[i] * n[i].dot(S);
    }
    const double k = jetProfileMean(settings_.profile) * arcLength() * depth_ / discrete;
    unitVelocity_.resize(p.size, 3);
    for (Label i = 0; i < p.size; ++i)
        unitVelocity_.row(i) = (-k * g[i]) * n[i].transpose();
    weight_.setOnes();
    applyAmplitude();
}

double JetCondition::targetFlowRate() const {
    return settings_.sign * settings_.amplitude * jetProfileMean(settings_.profile) * arcLength();
}

void JetCondition::setControl(double amplitude) {
    settings_.amplitude = amplitude;
    applyAmplitude();
}

ControlReport JetCondition::report(double meanVelocity, double diameter) const {
    return {"Qstar", normalisedFlowRate(*this, meanVelocity, diameter)};
}

void JetCondition::applyAmplitude() {
    ref_ = (settings_.sign * settings_.amplitude) * unitVelocity_;
}

std::vector<std::pair<std::string, std::string>> JetCondition::entries() const {
    const Vector& c = settings_.centre;
    // `{}` prints the shortest text that reads back to the same double: a restart continues exactly.
    return {{"profile", toString(settings_.profile)},
            {"centre", fmt::format("({} {} {})", c.x(), c.y(), c.z())},
            {"sign", fmt::format("{}", settings_.sign)},
            {"signal", settings_.signal},
            {"amplitude", fmt::format("{}", settings_.amplitude)}};
}

std::unique_ptr<BoundaryCondition> readJetCondition(const PolyMesh& mesh, Label patch, int nComponents,
                                                    const foam::Dict& d) {
    if (nComponents != 3)
        throw d.error("type", "'syntheticJet' applies to vector fields only");
    d.ignore("value"); // written for post-processors; the amplitude is what restarts read
    JetConditionSettings s;
    const std::string profile = d.wordOr("profile", "parabolic");
    try {
        s.profile = jetProfileFromString(profile);
    } catch (const InputError& e) {
        throw d.error("profile", e.what());
    }
    s.centre = d.finiteVector("centre");
    const double sign = d.scalar("sign");
    if (sign != 1.0 && sign != -1.0)
        throw d.error(
            "sign", fmt::format("sign must be 1 or -1 (jet2 has the opposite sign of jet1), not {:g}", sign));
    s.sign = static_cast<int>(sign);
    s.signal = d.wordOr("signal", "jet");
    s.amplitude = d.finiteScalarOr("amplitude", 0.0);
    try {
        return std::make_unique<JetCondition>(mesh, patch, s);
    } catch (const InputError& e) {
        throw d.error("centre", e.what()); // the geometry checks fail against the centre given
    }
}

double jetFlowRate(const PolyMesh& mesh, Label patch, const Eigen::MatrixXd& faceVelocity) {
    const Patch& p = mesh.patches()[patch];
    double q = 0.0;
    for (Label i = 0; i < p.size; ++i)
        q -= faceVelocity.row(i).dot(mesh.faceAreas()[p.start + i].transpose());
    return q / patchDepth(mesh, patch);
}

double normalisedFlowRate(const JetCondition& jet, double meanVelocity, double diameter) {
    return jetFlowRate(jet.mesh(), jet.patchIndex(), jet.refValue()) / (meanVelocity * diameter);
}

} // namespace dfdrl
