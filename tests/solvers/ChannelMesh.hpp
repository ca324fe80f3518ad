#pragma once
// The channel of the solver tests: 2 × 1 (H = 1), one cell thick; patches left, right, bottom,
// top; and the flow through it from rest: parabolic inlet, no-slip walls, fixed-pressure outlet.
#include <memory>

#include "finiteVolume/StandardConditions.hpp"
#include "mesh/BoxMesh.hpp"
#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl::test {

/// ny cells across and 2 ny along, smoothly distorted by `distortion` (BoxMeshSettings), each
/// quad split into two triangular prisms if `triangles`.
inline BoxMeshSettings channelMesh(int ny, double distortion, bool triangles) {
    BoxMeshSettings s;
    s.max = Vector(2.0, 1.0, 0.1);
    s.nx = 2 * ny;
    s.ny = ny;
    s.distortion = distortion;
    s.triangles = triangles;
    return s;
}

/// The flow with inlet peak velocity Um, stepping `time`; call initialiseFluxes() before advancing.
inline std::unique_ptr<IncompressibleFlow> channelFlow(const PolyMesh& mesh, Time& time, double Um,
                                                       double nu) {
    VolField U("U", mesh, 3, {0, 1, -1, 0, 0, 0, 0});
    VolField p("p", mesh, 1, {0, 2, -2, 0, 0, 0, 0});
    const Label left = mesh.findPatch("left"), right = mesh.findPatch("right");
    U.setCondition(left, std::make_unique<ParabolicInletCondition>(mesh, left, Um));
    U.setCondition(right, std::make_unique<ZeroGradientCondition>(mesh, right, 3));
    p.setCondition(left, std::make_unique<ZeroGradientCondition>(mesh, left, 1));
    p.setCondition(right, std::make_unique<FixedValueCondition>(mesh, right, Eigen::MatrixXd::Zero(1, 1)));
    for (const char* wall : {"bottom", "top"}) {
        const Label i = mesh.findPatch(wall);
        U.setCondition(i, std::make_unique<NoSlipCondition>(mesh, i));
        p.setCondition(i, std::make_unique<ZeroGradientCondition>(mesh, i, 1));
    }
    IncompressibleFlowSettings settings;
    settings.nu = nu;
    return std::make_unique<IncompressibleFlow>(mesh, time, std::move(U), std::move(p), settings);
}

} // namespace dfdrl::test
