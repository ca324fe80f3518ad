#pragma once
// Run-time selection of boundary conditions by the `type` of a patch entry in a field file
// (0/U, 0/p), as OpenFOAM does.  Each module adds its conditions with an explicit register
// function; an unknown type is an error that lists the valid ones.
//
//   inlet    { type parabolicInlet; Um 1.5; }     // Um: centre-line speed [m/s], or a time function
//   inlet    { type uniformFixedValue; uniformValue table ((0 (0 0 0)) (1 (1 0 0))); }
//   outlet   { type zeroGradient; }
//   walls    { type noSlip; }
//   cylinder { type fixedValue; value uniform (0 0 0); }
//   jet1     { type syntheticJet; centre (0.2 0.2 0); sign 1; }   // finiteVolume/JetCondition.hpp
//   cylinder { type rotatingWallVelocity; origin (0.2 0.2 0); axis (0 0 1); omega 0; }
//                                                   // finiteVolume/RotatingWallCondition.hpp
#include <memory>

#include "core/Registry.hpp"
#include "fields/VolField.hpp"
#include "io/FoamFile.hpp"

namespace dfdrl {

using BoundaryConditionRegistry = Registry<BoundaryCondition, const PolyMesh&, Label, int, const foam::Dict&>;

/// The registry, with the standard conditions registered on first use.
BoundaryConditionRegistry& boundaryConditions();

/// fixedValue, uniformFixedValue, zeroGradient, noSlip, parabolicInlet, symmetry, symmetryPlane,
/// syntheticJet, rotatingWallVelocity.
void registerStandardBoundaryConditions(BoundaryConditionRegistry& registry);

} // namespace dfdrl
