#pragma once
// The reward of the drag-reduction task (paper eq. 2.4):
//
//     r = C_D,baseline − ⟨C_D⟩_T − w |⟨C_L⟩_T|,
//
// ⟨·⟩_T the mean over the samples of the last action period (one per time step; the environment's
// rewardWindow may set another T), w = 0.1.
// The lift penalty keeps the agent from the "cheating" strategy of a large steady lift that
// lowers the drag (paper §4.3.2).  C_D,baseline is the mean drag of the uncontrolled flow,
// measured from the stored uncontrolled run's force file (baselineDrag), never typed in.
#include <span>

#include "core/Error.hpp"
#include "postProcessing/ForceHistory.hpp"

namespace dfdrl {

struct RewardSettings {
    double baselineCd = 0.0;
    double liftWeight = 0.1;
};

/// r over one action period's samples; throws Error if the spans are empty or differ in size.
double dragReward(const RewardSettings& settings, std::span<const double> cd, std::span<const double> cl);

/// Mean C_D of `history` (columns Time, Cd, Cl) over whole lift periods within [from, to]:
/// from the first to the last upward zero crossing of C_L − mean C_L, so that a window that
/// does not hold a whole number of periods does not bias the mean.  A lift that does not fluctuate
/// (σ(C_L) ≤ sheddingThreshold · max(|⟨C_D⟩|, |⟨C_L⟩|), as forceStatistics) is a steady flow when C_D moves
/// by at most that fraction over the window: its baseline is the mean C_D.  InputError naming the
/// history's files if the window holds fewer than two periods of a fluctuating lift, or the flow is
/// neither periodic nor steady.
double baselineDrag(const ForceHistory& history, double from, double to);

} // namespace dfdrl
