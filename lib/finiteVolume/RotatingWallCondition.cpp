#include "finiteVolume/RotatingWallCondition.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace dfdrl {

RotatingWallCondition::RotatingWallCondition(const PolyMesh& mesh, Label patch,
                                             const RotatingWallSettings& settings)
    : BoundaryCondition(mesh, patch, 3), settings_(settings) {
    const Patch& p = this->patch();
    const double length = settings_.axis.norm();
    if (!(length > 0.0))
        throw InputError(fmt::format("rotatingWallVelocity patch '{}': the axis must not be zero", p.name));
    const Vector axis = settings_.axis / length;
    const Eigen::Vector3i& solved = mesh.solutionDirections();
    if ((solved.array() == 0).any())
        for (int d = 0; d < 3; ++d)
            if (solved[d] && std::abs(axis[d]) > 1e-12)
                throw InputError(
                    fmt::format("rotatingWallVelocity patch '{}': the axis ({:g} {:g} {:g}) is not "
                                "normal to the plane of the 2D mesh, so the wall would move out of it",
                                p.name, settings_.axis.x(), settings_.axis.y(), settings_.axis.z()));
    unitVelocity_.resize(p.size, 3);
    for (Label i = 0; i < p.size; ++i) {
        const Label f = p.start + i;
        // Both in the solution plane: a 2D mesh's face areas and centres carry round-off in the empty
        // direction, which would otherwise put a 1e-19 velocity into it.
        Vector n = mesh.faceAreas()[f];
        Vector v = axis.cross(mesh.faceCentres()[f] - settings_.origin);
        for (int d = 0; d < 3; ++d)
            if (!solved[d])
                n[d] = v[d] = 0.0;
        n.normalize();
        v -= n.dot(v) * n;
        unitVelocity_.row(i) = v.transpose();
    }
    weight_.setOnes();
    setControl(settings_.omega);
}

void RotatingWallCondition::setControl(double omega) {
    settings_.omega = omega;
    ref_ = omega * unitVelocity_;
}

std::vector<std::pair<std::string, std::string>> RotatingWallCondition::entries() const {
    const Vector& o = settings_.origin;
    const Vector& a = settings_.axis;
    // `{}` prints the shortest text that reads back to the same double: a restart continues exactly.
    return {{"origin", fmt::format("({} {} {})", o.x(), o.y(), o.z())},
            {"axis", fmt::format("({} {} {})", a.x(), a.y(), a.z())},
            {"omega", fmt::format("{}", settings_.omega)},
            {"signal", settings_.signal}};
}

std::unique_ptr<BoundaryCondition> readRotatingWallCondition(const PolyMesh& mesh, Label patch,
                                                             int nComponents, const foam::Dict& d) {
    if (nComponents != 3)
        throw d.error("type", "'rotatingWallVelocity' applies to vector fields only");
    d.ignore("value"); // written for post-processors; omega is what restarts read
    RotatingWallSettings s;
    s.origin = d.finiteVector("origin");
    s.axis = d.finiteVector("axis");
    s.omega = d.finiteScalar("omega");
    s.signal = d.wordOr("signal", mesh.patches()[patch].name);
    try {
        return std::make_unique<RotatingWallCondition>(mesh, patch, s);
    } catch (const InputError& e) {
        throw d.error("axis", e.what()); // the geometry checks fail against the axis given
    }
}

} // namespace dfdrl
