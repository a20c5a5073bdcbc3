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
//
// Sizing also needs each fruitlet in min_views frames (association drops
// smaller clusters), which a whole view alone does not buy: with 4 frames in
// 60 s a planner that seeks each fruitlet's whole view from its own side
// leaves the others in too few frames. So a fruitlet seen in fewer frames
// adds view_gain * d_i(c) as well, d_i the share of a detection c buys. A
// detection needs a mask of some pixels, not a whole view: with
// detect_pixels set, d_i = min(1, predicted mask pixels / detect_pixels), so
// a view that shows a hidden fruitlet at all counts as much as one that shows
// a visible one whole; with 0, d_i = v_i(c).
//
// The map cannot hold everything that hides a fruitlet: a branch nearer the
// camera than the stereo search reaches is never mapped, so the view behind
// it keeps its promise and the planner returns to it. A view that showed less
// than predicted is kept with its track (MissedView), and with
// missed_view_spread > 0 each such view scales v_i(c) by
// 1 - shortfall * exp(-theta^2 / (2 spread^2)), theta the angle at the
// fruitlet between c's camera and the missed view's: the views beside a miss
// are trusted less, the far side not at all less.

#include <algorithm>
#include <cmath>
#include <fvp/map/visibility.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <vector>

namespace fvp {

struct WholeViewConfig {
  double lambda = 1.0;  // weight of the exploration IG against whole-view gain
  /// The IG that explores: the attention IG (as FVP), or the unknown-voxel IG
  /// (as NAG-FVP), which leads away from the views already taken.
  bool unknown_exploration = false;
  double whole_threshold = 0.9;  // v* from which a fruitlet counts as seen whole
  int min_views = 3;             // frames sizing's association needs (its min_cluster)
  double view_gain = 0.5;        // worth of a view of a fruitlet seen in fewer frames
  /// Predicted mask pixels that count as a detection (0: credit the visible share).
  double detect_pixels = 0;
  /// Candidates on the cap around the Attention Region added to each round,
  /// so that sides no fruitlet's own samples reach can be scored too.
  int region_points = 0;
  /// Angular reach (radians) of a missed view's distrust; 0 keeps none.
  double missed_view_spread = 0;
  VisibilityOptions visibility;
};

/// Share of a detection (0..1) that a view buys for a fruitlet of `radius`
/// at `depth` whose silhouette it shows `visible` of, with focal length `fx`.
inline double detectionCredit(double visible, double radius, double depth, double fx,
                              double detect_pixels) {
  if (!(detect_pixels > 0)) return visible;
  if (!(depth > 0)) return 0;
  const double silhouette_radius_px = fx * radius / depth;
  const double pixels = visible * M_PI * silhouette_radius_px * silhouette_radius_px;
  return std::min(1.0, pixels / detect_pixels);
}

/// The share of a predicted view of `track` from `eye` that its missed views
/// leave: the product over them of 1 - shortfall * exp(-theta^2 / (2 spread^2)).
inline double missedViewTrust(const FruitletTrack& track, const Eigen::Vector3d& eye,
                              double spread) {
  if (!(spread > 0)) return 1;
  const Eigen::Vector3d to_eye = eye - track.sphere.centre;
  double trust = 1;
  for (const MissedView& m : track.missed) {
    const Eigen::Vector3d to_miss = m.eye - track.sphere.centre;
    const double theta = std::atan2(to_eye.cross(to_miss).norm(), to_eye.dot(to_miss));
    trust *= 1 - m.shortfall * std::exp(-theta * theta / (2 * spread * spread));
  }
  return trust;
}

/// sum_i max(0, v_i(pose) - v_i*) + view_gain * sum_{views_i < min_views} d_i(pose),
/// each v_i scaled by missedViewTrust.
template <class Map>
double wholeViewGain(const Map& map, const StereoCamera& camera, const Pose& pose,
                     const std::vector<FruitletTrack>& tracks, const WholeViewConfig& config) {
  double gain = 0;
  for (const FruitletTrack& t : tracks) {
    const bool needs_views = t.views < config.min_views;
    if (t.best_visible >= 1 && !needs_views) continue;
    const double v = visibleFraction(map, camera, pose, t.sphere, config.visibility) *
                     missedViewTrust(t, pose.translation(), config.missed_view_spread);
    gain += std::max(0.0, v - t.best_visible);
    if (needs_views) {
      const double depth = (t.sphere.centre - pose.translation()).norm();
      gain += config.view_gain *
              detectionCredit(v, t.sphere.radius, depth, camera.fx(), config.detect_pixels);
    }
  }
  return gain;
}

/// The centres of the tracks not yet seen whole or in min_views frames:
/// where the planner samples views beside the ROI frontiers.
inline std::vector<Eigen::Vector3d> unfinishedFruitlets(const std::vector<FruitletTrack>& tracks,
                                                        const WholeViewConfig& config) {
  std::vector<Eigen::Vector3d> centres;
  for (const FruitletTrack& t : tracks)
    if (t.best_visible < config.whole_threshold || t.views < config.min_views)
      centres.push_back(t.sphere.centre);
  return centres;
}

}  // namespace fvp
