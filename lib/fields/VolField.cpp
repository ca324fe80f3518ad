#include "fields/VolField.hpp"

#include "core/Error.hpp"

namespace dfdrl {

Vector tangentialOffset(const PolyMesh& mesh, Label face) {
    const Vector r = mesh.faceCentres()[face] - mesh.cellCentres()[mesh.owner()[face]];
    const Vector n = mesh.faceAreas()[face].normalized();
    return r - r.dot(n) * n;
}

BoundaryCondition::BoundaryCondition(const PolyMesh& mesh, Label patch, int nComponents)
    : mesh_(mesh), patch_(patch), nComponents_(nComponents) {
    const Label n = mesh.patches()[patch].size;
    weight_ = Eigen::MatrixXd::Zero(n, nComponents);
    ref_ = Eigen::MatrixXd::Zero(n, nComponents);
}

void BoundaryCondition::evaluate(const Eigen::MatrixXd& cellValues, Eigen::Ref<Eigen::MatrixXd> faceValues,
                                 const CellGradients* grad) const {
    const Patch& p = patch();
    const auto& owner = mesh_.owner();
    for (Label i = 0; i < p.size; ++i) {
        const Label f = p.start + i, c = owner[f];
        const Vector t = grad ? tangentialOffset(mesh_, f) : Vector::Zero();
        for (int k = 0; k < nComponents_; ++k) {
            double extrapolated = cellValues(c, k);
            if (grad)
                extrapolated +=
                    (*grad)(c, 3 * k) * t.x() + (*grad)(c, 3 * k + 1) * t.y() + (*grad)(c, 3 * k + 2) * t.z();
            faceValues(i, k) = weight_(i, k) * ref_(i, k) + (1.0 - weight_(i, k)) * extrapolated;
        }
    }
}

VolField::VolField(std::string name, const PolyMesh& mesh, int nComponents,
                   const foam::Dimensions& dimensions)
    : name_(std::move(name)), mesh_(mesh), nComponents_(nComponents), dimensions_(dimensions),
      cells_(Eigen::MatrixXd::Zero(mesh.nCells(), nComponents)),
      boundary_(Eigen::MatrixXd::Zero(mesh.nFaces() - mesh.nInternalFaces(), nComponents)),
      conditions_(mesh.patches().size()) {}

void VolField::setCondition(Label patch, std::unique_ptr<BoundaryCondition> bc) {
    conditions_.at(patch) = std::move(bc);
}

void VolField::checkConditions() const {
    for (std::size_t i = 0; i < conditions_.size(); ++i) {
        const Patch& p = mesh_.patches()[i];
        if (p.type != "empty" && !conditions_[i])
            throw MeshError(fmt::format("field '{}': patch '{}' has no boundary condition", name_, p.name));
    }
}

void VolField::updateBoundary(double time) {
    for (auto& bc : conditions_)
        if (bc)
            bc->update(time);
    evaluateBoundary();
}

void VolField::evaluateBoundary(const CellGradients* cellGradients) {
    const Label nInternal = mesh_.nInternalFaces();
    for (auto& bc : conditions_)
        if (bc)
            bc->evaluate(cells_, boundary_.middleRows(bc->patch().start - nInternal, bc->size()),
                         cellGradients);
}

} // namespace dfdrl
