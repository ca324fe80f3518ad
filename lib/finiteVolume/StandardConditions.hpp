#pragma once
// The standard boundary conditions (mixed form, see fields/VolField.hpp):
//   fixedValue     u_b = value (uniform, or one value per face)          w = 1
//   noSlip         u_b = 0 (vectors)                                     w = 1
//   zeroGradient   u_b = u_P                                             w = 0
//   parabolicInlet u_b = 4 Um(t) s (H − s) / H² · e  across the patch     w = 1
//   uniformFixedValue u_b = f(t), the same on every face                  w = 1
// (Um(t) and f(t): time functions, finiteVolume/TimeFunction.hpp)
//   symmetry       normal component 0, tangential zero gradient (patches aligned with a
//                  coordinate plane); for scalars the same as zeroGradient
#include <memory>

#include "fields/VolField.hpp"
#include "finiteVolume/TimeFunction.hpp"

namespace dfdrl {

class FixedValueCondition : public BoundaryCondition {
public:
    /// values: one row per face, or a single row applied to all faces.
    FixedValueCondition(const PolyMesh& mesh, Label patch, const Eigen::MatrixXd& values);
    std::string type() const override { return "fixedValue"; }
};

class NoSlipCondition : public BoundaryCondition {
public:
    NoSlipCondition(const PolyMesh& mesh, Label patch);
    std::string type() const override { return "noSlip"; }
};

class ZeroGradientCondition : public BoundaryCondition {
public:
    ZeroGradientCondition(const PolyMesh& mesh, Label patch, int nComponents);
    std::string type() const override { return "zeroGradient"; }
};

class ParabolicInletCondition : public BoundaryCondition {
public:
    /// Um: centre-line speed; the profile spans the patch's extent in its longest in-plane direction
    /// and points along `direction` (default: into the domain, normal to the patch).
    ParabolicInletCondition(const PolyMesh& mesh, Label patch, double Um, const Vector* direction = nullptr);
    /// The same with a centre-line speed that varies in time (set by update()).
    ParabolicInletCondition(const PolyMesh& mesh, Label patch, TimeFunctionEntry Um,
                            const Vector* direction = nullptr);
    std::string type() const override { return "parabolicInlet"; }
    void update(double time) override;
    std::vector<std::pair<std::string, std::string>> entries() const override;

private:
    void makeProfile(const Vector* direction);
    TimeFunctionEntry Um_;
    Eigen::MatrixXd unitProfile_; // the face values for Um = 1
    Vector direction_;
};

class UniformFixedValueCondition : public BoundaryCondition {
public:
    UniformFixedValueCondition(const PolyMesh& mesh, Label patch, int nComponents, TimeFunctionEntry value);
    std::string type() const override { return "uniformFixedValue"; }
    void update(double time) override;
    std::vector<std::pair<std::string, std::string>> entries() const override { return value_.entries; }

private:
    TimeFunctionEntry value_;
};

class SymmetryCondition : public BoundaryCondition {
public:
    SymmetryCondition(const PolyMesh& mesh, Label patch, int nComponents);
    std::string type() const override { return "symmetry"; }
};

} // namespace dfdrl
