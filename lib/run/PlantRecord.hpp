#pragma once
// Which plant a written state belongs to, so that a training does not start its episodes from the
// developed flow of another one (issue 14: the tutorials differ in ν and the inlet only).
//
// cylinderFoamDRL writes `<time>/uniform/flowProperties` with every time (the ν the flow was computed
// with).  Before a training or an evaluation starts from a state, checkStateBelongsToPlant compares:
//   - that ν with constant/transportProperties';
//   - the U conditions of the state's patches with those of the case's initial folder (0/U), entry by
//     entry but for `value` (the state's boundary values), on every patch that no actuator drives
//     (the jets write their own amplitude into the state).
// A difference is an InputError naming the case's file, line and key and the state's value.
#include <filesystem>

#include "solvers/IncompressibleFlow.hpp"

namespace dfdrl {

/// Writes timeDir/uniform/flowProperties for `flow`.
void writePlantRecord(const std::filesystem::path& timeDir, const IncompressibleFlow& flow);

/// Throws InputError when the state in stateDir was made for another plant than the case's
/// (transportProperties, the U conditions of initialDir); warns when the state has no record.
void checkStateBelongsToPlant(const std::filesystem::path& caseDir, const std::filesystem::path& initialDir,
                              const std::filesystem::path& stateDir, const IncompressibleFlow& flow);

} // namespace dfdrl
