#pragma once
// The whole-view planner's utility (docs/design.md#whole-view-planner): a
// fruitlet is sized from a view in which it is whole, so a candidate view c
// is worth the visible share it adds over the best seen so far, summed over
// the fruitlets found, plus the attention IG that finds new ones, per second
// of robot time:
//
//   U(c) = [ sum_i max(0, v_i(c) - v_i*) + lambda * IG_attention(c) ] / T(c)
//
// v_i(c) is visibleFraction (fvp/map/visibility.hpp) of track i, v_i* its
// best observed share (FruitletTracker), T(c) the time to reach c and
// capture there (estimatedMoveSeconds plus the capture latency).

#include <algorithm>
#include <fvp/map/visibility.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <vector>

namespace fvp {

struct WholeViewConfig {
  double lambda = 1.0;            // weight of the attention IG against whole-view gain
  double whole_threshold = 0.9;   // v* from which a fruitlet counts as seen whole
  VisibilityOptions visibility;
};

/// sum_i max(0, v_i(pose) - v_i*) over `tracks`.
template <class Map>
double wholeViewGain(const Map& map, const StereoCamera& camera, const Pose& pose,
                     const std::vector<FruitletTrack>& tracks, const VisibilityOptions& options) {
  double gain = 0;
  for (const FruitletTrack& t : tracks)
    if (t.best_visible < 1)
      gain += std::max(0.0, visibleFraction(map, camera, pose, t.sphere, options) - t.best_visible);
  return gain;
}

/// The centres of the tracks not yet seen whole: where the planner samples
/// views beside the ROI frontiers.
inline std::vector<Eigen::Vector3d> unfinishedFruitlets(const std::vector<FruitletTrack>& tracks,
                                                        double whole_threshold) {
  std::vector<Eigen::Vector3d> centres;
  for (const FruitletTrack& t : tracks)
    if (t.best_visible < whole_threshold) centres.push_back(t.sphere.centre);
  return centres;
}

}  // namespace fvp
