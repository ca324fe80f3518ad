#include "finiteVolume/BoundaryConditions.hpp"

#include "finiteVolume/JetCondition.hpp"
#include "finiteVolume/RotatingWallCondition.hpp"
#include "finiteVolume/StandardConditions.hpp"

namespace dfdrl {

namespace {

Eigen::MatrixXd readValues(const foam::Dict& d, const std::string& key, Label n, int nComponents) {
    if (nComponents == 1) {
        const std::vector<Scalar> v = d.scalarField(key, n);
        return Eigen::Map<const Eigen::MatrixXd>(v.data(), n, 1);
    }
    const std::vector<Vector> v = d.vectorField(key, n);
    Eigen::MatrixXd m(n, 3);
    for (Label i = 0; i < n; ++i)
        m.row(i) = v[i].transpose();
    return m;
}

void requireVector(const foam::Dict& d, int nComponents, const char* type) {
    if (nComponents != 3)
        throw d.error("type", fmt::format("'{}' applies to vector fields only", type));
}

} // namespace

void registerStandardBoundaryConditions(BoundaryConditionRegistry& r) {
    r.add("fixedValue", [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
        return std::make_unique<FixedValueCondition>(m, p, readValues(d, "value", m.patches()[p].size, nc));
    });
    r.add("zeroGradient", [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
        d.ignore("value"); // written for post-processors, not read
        return std::make_unique<ZeroGradientCondition>(m, p, nc);
    });
    r.add("noSlip", [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
        requireVector(d, nc, "noSlip");
        d.ignore("value");
        return std::make_unique<NoSlipCondition>(m, p);
    });
    r.add("parabolicInlet", [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
        requireVector(d, nc, "parabolicInlet");
        d.ignore("value");
        TimeFunctionEntry Um = readTimeFunction(d, "Um", 1);
        if (d.has("direction")) {
            const Vector dir = d.finiteVector("direction");
            return std::make_unique<ParabolicInletCondition>(m, p, std::move(Um), &dir);
        }
        return std::make_unique<ParabolicInletCondition>(m, p, std::move(Um));
    });
    r.add("uniformFixedValue", [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
        d.ignore("value");
        return std::make_unique<UniformFixedValueCondition>(m, p, nc,
                                                            readTimeFunction(d, "uniformValue", nc));
    });
    for (const char* name : {"symmetry", "symmetryPlane"})
        r.add(name, [](const PolyMesh& m, Label p, int nc, const foam::Dict& d) {
            d.ignore("value");
            return std::make_unique<SymmetryCondition>(m, p, nc);
        });
    // Synthetic jets on the cylinder (finiteVolume/JetCondition.hpp); amplitude set via ControlledCondition.
    r.add("syntheticJet", readJetCondition);
    // A wall rotating at a rate set the same way (finiteVolume/RotatingWallCondition.hpp); OpenFOAM's name.
    r.add("rotatingWallVelocity", readRotatingWallCondition);
}

BoundaryConditionRegistry& boundaryConditions() {
    static BoundaryConditionRegistry registry = [] {
        BoundaryConditionRegistry r("boundary condition");
        registerStandardBoundaryConditions(r);
        return r;
    }();
    return registry;
}

} // namespace dfdrl
