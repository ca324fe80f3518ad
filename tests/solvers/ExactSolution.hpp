#pragma once
// Pieces of the tests against exact unsteady solutions: a wall or inlet condition that imposes
// the exact velocity at the time the solver asks for, the largest velocity error over the
// cells, and the observed order between two meshes.
#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl::test {

using VelocityField = std::function<Vector(const Vector& x, double t)>;

class ExactVelocityCondition : public BoundaryCondition {
public:
    ExactVelocityCondition(const PolyMesh& mesh, Label patch, VelocityField exact)
        : BoundaryCondition(mesh, patch, 3), exact_(std::move(exact)) {
        weight_.setOnes();
        update(0.0);
    }
    std::string type() const override { return "exactVelocity"; }
    void update(double time) override {
        for (Label i = 0; i < size(); ++i)
            ref_.row(i) = exact_(mesh().faceCentres()[patch().start + i], time).transpose();
    }

private:
    VelocityField exact_;
};

/// Sets the cells of U to the exact velocity at t = 0.
inline void setExactVelocity(VolField& U, const VelocityField& exact) {
    for (Label c = 0; c < U.mesh().nCells(); ++c)
        U.cells().row(c) = exact(U.mesh().cellCentres()[c], 0.0).transpose();
}

/// max |u − u_exact| over the cells at the flow's time.
inline double maxVelocityError(const IncompressibleFlow& flow, const VelocityField& exact) {
    double error = 0.0;
    for (Label c = 0; c < flow.mesh().nCells(); ++c) {
        const Vector u = flow.U().cells().row(c).transpose();
        error = std::max(error, (u - exact(flow.mesh().cellCentres()[c], flow.time().value())).norm());
    }
    return error;
}

/// Prints the two errors and the order between them and expects more than 1.7.
inline void expectSecondOrder(double coarse, double fine, const char* what) {
    const double order = std::log2(coarse / fine);
    std::printf("max velocity error %s: %.4e -> %.4e: order %.2f\n", what, coarse, fine, order);
    EXPECT_GT(order, 1.7) << "errors " << coarse << " -> " << fine;
}

} // namespace dfdrl::test
