#include "finiteVolume/StandardConditions.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace dfdrl {

FixedValueCondition::FixedValueCondition(const PolyMesh& mesh, Label patch, const Eigen::MatrixXd& values)
    : BoundaryCondition(mesh, patch, static_cast<int>(values.cols())) {
    weight_.setOnes();
    if (values.rows() == 1)
        ref_ = values.replicate(size(), 1);
    else if (values.rows() == size())
        ref_ = values;
    else
        throw InputError(fmt::format("patch '{}': {} values given for {} faces", this->patch().name,
                                     values.rows(), size()));
}

NoSlipCondition::NoSlipCondition(const PolyMesh& mesh, Label patch) : BoundaryCondition(mesh, patch, 3) {
    weight_.setOnes();
}

ZeroGradientCondition::ZeroGradientCondition(const PolyMesh& mesh, Label patch, int nComponents)
    : BoundaryCondition(mesh, patch, nComponents) {}

ParabolicInletCondition::ParabolicInletCondition(const PolyMesh& mesh, Label patch, double Um,
                                                 const Vector* direction)
    : BoundaryCondition(mesh, patch, 3) {
    Um_.function = constantTimeFunction(Eigen::VectorXd::Constant(1, Um));
    Um_.entries = {{"Um", fmt::format("{}", Um)}};
    makeProfile(direction);
}

ParabolicInletCondition::ParabolicInletCondition(const PolyMesh& mesh, Label patch, TimeFunctionEntry Um,
                                                 const Vector* direction)
    : BoundaryCondition(mesh, patch, 3), Um_(std::move(Um)) {
    makeProfile(direction);
}

void ParabolicInletCondition::makeProfile(const Vector* direction) {
    const Patch& p = this->patch();
    weight_.setOnes();
    unitProfile_.setZero(p.size, 3);
    if (p.size == 0)
        return;
    Vector meanS = Vector::Zero();
    for (Label f = p.start; f < p.end(); ++f)
        meanS += mesh().faceAreas()[f];
    direction_ = direction ? direction->normalized() : Vector(-meanS.normalized());

    // The profile coordinate: the in-plane direction of the patch's largest extent.
    Vector lo = Vector::Constant(1e300), hi = Vector::Constant(-1e300);
    for (Label f = p.start; f < p.end(); ++f)
        for (Label v : mesh().faces()[f]) {
            lo = lo.cwiseMin(mesh().points()[v]);
            hi = hi.cwiseMax(mesh().points()[v]);
        }
    const Eigen::Vector3i& solD = mesh().solutionDirections();
    int axis = -1;
    for (int d = 0; d < 3; ++d)
        if (solD[d] && (axis < 0 || hi[d] - lo[d] > hi[axis] - lo[axis]))
            axis = d;
    const double H = hi[axis] - lo[axis];
    for (Label i = 0; i < p.size; ++i) {
        const double s = mesh().faceCentres()[p.start + i][axis] - lo[axis];
        unitProfile_.row(i) = 4.0 * s * (H - s) / (H * H) * direction_.transpose();
    }
    update(0.0);
}

void ParabolicInletCondition::update(double time) {
    ref_ = Um_.function->value(time)[0] * unitProfile_;
}

std::vector<std::pair<std::string, std::string>> ParabolicInletCondition::entries() const {
    std::vector<std::pair<std::string, std::string>> e = Um_.entries;
    e.emplace_back("direction", fmt::format("({} {} {})", direction_.x(), direction_.y(), direction_.z()));
    return e;
}

UniformFixedValueCondition::UniformFixedValueCondition(const PolyMesh& mesh, Label patch, int nComponents,
                                                       TimeFunctionEntry value)
    : BoundaryCondition(mesh, patch, nComponents), value_(std::move(value)) {
    weight_.setOnes();
    update(0.0);
}

void UniformFixedValueCondition::update(double time) {
    const Eigen::VectorXd v = value_.function->value(time);
    for (Label i = 0; i < size(); ++i)
        ref_.row(i) = v.transpose();
}

SymmetryCondition::SymmetryCondition(const PolyMesh& mesh, Label patch, int nComponents)
    : BoundaryCondition(mesh, patch, nComponents) {
    if (nComponents == 1)
        return; // zero gradient
    const Patch& p = this->patch();
    for (Label i = 0; i < p.size; ++i) {
        const Vector n = mesh.faceAreas()[p.start + i].normalized();
        for (int d = 0; d < 3; ++d) {
            const double n2 = n[d] * n[d];
            if (n2 > 1e-12 && n2 < 1.0 - 1e-12)
                throw InputError(
                    fmt::format("symmetry patch '{}': face {} is not aligned with a coordinate "
                                "plane (normal ({:g} {:g} {:g})); only aligned symmetry planes are "
                                "supported",
                                p.name, p.start + i, n.x(), n.y(), n.z()));
            weight_(i, d) = n2 > 0.5 ? 1.0 : 0.0; // normal component fixed at 0
        }
    }
}

} // namespace dfdrl
