#pragma once
// The three occupancy classes the planner reasons with (docs/design.md#dual-map):
// unknown = no node or 0.4 < p <= 0.6, free = p <= 0.4, occupied = p > 0.6.

#include <cmath>

namespace fvp {

enum class VoxelState { Unknown, Free, Occupied };

const char* voxelStateName(VoxelState state);

/// Occupancy class of a node's log-odds. The bounds are compared in log-odds
/// with a small tolerance so that a single miss at p_miss = 0.4 (log-odds
/// -0.405, which float rounding can land either side of 0.4) counts as free.
inline VoxelState classifyLogOdds(float log_odds) {
  constexpr double kFreeLogOdds = -0.40546510810816444;     // log(0.4 / 0.6)
  constexpr double kOccupiedLogOdds = 0.40546510810816444;  // log(0.6 / 0.4)
  constexpr double kTolerance = 1e-5;
  if (log_odds <= kFreeLogOdds + kTolerance) return VoxelState::Free;
  if (log_odds > kOccupiedLogOdds + kTolerance) return VoxelState::Occupied;
  return VoxelState::Unknown;
}

}  // namespace fvp
