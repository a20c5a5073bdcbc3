#pragma once
// The fruitlets found so far, tracked online for the whole-view planner
// (docs/design.md#whole-view-planner). Each new frame's detections are
// registered to the tracks by one translation (the median offset of their
// nearest-track pairs, which absorbs the pose drift that sizing's
// registration solves for offline) and associated one to one with the
// nearest track within a gate; a detection left over starts a track.
//
// A track keeps its centre (mean of its registered detections), its radius
// (the largest mask radius over its views, clamped to the fruitlet size
// range: an occluded view only shrinks the mask) and the best visible share
// seen so far, v* (WholeViewGain), and the views that showed less of it than
// the map predicted (MissedView).
//
// The association core is a header template so that it can be tested and
// reused on bare positions; the image side (masks, disparities) is compiled.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/visibility.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace fvp {

/// A view that showed less of a fruitlet than the map predicted from there:
/// something the map cannot hold hides it from that side, such as a branch
/// nearer the camera than the stereo search reaches.
struct MissedView {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // camera position, world frame
  double shortfall = 0;  // share of the predicted view that was not seen, (0, 1]
};

struct FruitletTrack {
  FruitletSphere sphere;
  double best_visible = 0;  // v*: the best visible share of its silhouette seen so far
  int views = 0;            // detections associated with it
  std::vector<MissedView> missed;
};

/// A frame's detection as the tracker sees it.
struct TrackedDetection {
  int label = 0;                                       // mask label
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre estimate, world frame
  double radius = 0;                                   // from the mask's spread, metres
  double depth = 0;                                    // of its centre from the camera, metres
  int pixels = 0;                                      // mask pixels
  int track = -1;                                      // index of its track once associated
};

struct TrackerOptions {
  /// A detection joins a track only when its registered centre lies within
  /// this distance (fruitlets of a cluster sit 1-2 cm apart, centre to centre).
  double gate = 0.008;
  /// Largest frame offset the registration accepts (pose drift), metres.
  double max_offset = 0.01;
  /// Two tracks whose centres lie closer than this share of the sum of their
  /// radii are one fruitlet seen twice (a partial view's centre is biased
  /// toward its visible side and may miss the gate); real fruitlets do not
  /// interpenetrate that far.
  double merge_fraction = 0.7;
  /// Fruitlet radius range: 7-14 mm across.
  double min_radius = 0.0035;
  double max_radius = 0.007;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void TrackerOptions::validate() const {
  requireOption("TrackerOptions", "gate", gate, Range::positive(1));
  requireOption("TrackerOptions", "max_offset", max_offset, Range::nonNegative(1));
  requireOption("TrackerOptions", "merge_fraction", merge_fraction, Range::closed(0, 10));
  requireOption("TrackerOptions", "min_radius", min_radius, Range::positive(1));
  requireOption("TrackerOptions", "max_radius", max_radius, Range::closed(min_radius, 1));
}

/// The translation that moves the frame's detections onto the tracks: the
/// per-axis median of (track - detection) over each detection's nearest
/// track within max_offset + gate; zero with no such pair.
inline Eigen::Vector3d frameOffset(const std::vector<Eigen::Vector3d>& tracks,
                                   const std::vector<Eigen::Vector3d>& detections,
                                   const TrackerOptions& options) {
  std::vector<double> dx, dy, dz;
  for (const Eigen::Vector3d& p : detections) {
    double best = options.max_offset + options.gate;
    std::optional<Eigen::Vector3d> offset;
    for (const Eigen::Vector3d& t : tracks)
      if (const double d = (t - p).norm(); d < best) best = d, offset = t - p;
    if (!offset) continue;
    dx.push_back(offset->x()), dy.push_back(offset->y()), dz.push_back(offset->z());
  }
  if (dx.empty()) return Eigen::Vector3d::Zero();
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  Eigen::Vector3d offset(median(dx), median(dy), median(dz));
  if (offset.norm() > options.max_offset) offset *= options.max_offset / offset.norm();
  return offset;
}

/// One-to-one association of registered detections with tracks: pairs in
/// ascending distance, each within `gate`; -1 for a detection left over.
/// Pairs of tracks to merge, (kept, merged into it) with kept < merged:
/// centres closer than merge_fraction * (r_a + r_b), nearest pairs first,
/// each track in one pair at most.
inline std::vector<std::pair<std::size_t, std::size_t>> overlappingTracks(
    const std::vector<FruitletSphere>& spheres, double merge_fraction) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> close;
  for (std::size_t a = 0; a < spheres.size(); ++a)
    for (std::size_t b = a + 1; b < spheres.size(); ++b) {
      const double d = (spheres[a].centre - spheres[b].centre).norm();
      if (d < merge_fraction * (spheres[a].radius + spheres[b].radius)) close.emplace_back(d, a, b);
    }
  std::sort(close.begin(), close.end());
  std::vector<bool> used(spheres.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [d, a, b] : close)
    if (!used[a] && !used[b]) {
      used[a] = used[b] = true;
      pairs.emplace_back(a, b);
    }
  return pairs;
}

inline std::vector<int> associateNearest(const std::vector<Eigen::Vector3d>& tracks,
                                         const std::vector<Eigen::Vector3d>& detections,
                                         double gate) {
  struct Pair {
    double distance;
    std::size_t track, detection;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < tracks.size(); ++t)
    for (std::size_t d = 0; d < detections.size(); ++d)
      if (const double dist = (tracks[t] - detections[d]).norm(); dist <= gate)
        pairs.push_back({dist, t, d});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance != b.distance
               ? a.distance < b.distance
               : std::tie(a.track, a.detection) < std::tie(b.track, b.detection);
  });
  std::vector<int> match(detections.size(), -1);
  std::vector<bool> taken(tracks.size(), false);
  for (const Pair& p : pairs)
    if (!taken[p.track] && match[p.detection] < 0) {
      taken[p.track] = true;
      match[p.detection] = static_cast<int>(p.track);
    }
  return match;
}

class FruitletTracker {
 public:
  explicit FruitletTracker(TrackerOptions options = {}) : options_(options) { options_.validate(); }

  /// Registers and associates the detections of one frame (mask labels with
  /// a centroid; `attention` limits the points as sizing's centroids do) and
  /// updates the tracks; returns the detections with their track (indices
  /// valid until the next call, which first merges tracks that overlap).
  std::vector<TrackedDetection> addFrame(const cv::Mat& disparity, const cv::Mat& mask,
                                         const Pose& pose, const StereoCamera& camera,
                                         const std::optional<AttentionRegion>& attention);

  /// Raises track `index`'s v* to `visible` when larger.
  void observe(std::size_t index, double visible);
  /// Records that a view from `eye` showed `observed` of track `index`
  /// where the map predicted `predicted`; nothing when it showed as much.
  void compare(std::size_t index, const Eigen::Vector3d& eye, double predicted, double observed);

  const std::vector<FruitletTrack>& tracks() const { return tracks_; }
  /// Restores saved tracks (fvp-step).
  void setTracks(std::vector<FruitletTrack> tracks) { tracks_ = std::move(tracks); }
  const TrackerOptions& options() const { return options_; }

 private:
  void mergeOverlapping();

  TrackerOptions options_;
  std::vector<FruitletTrack> tracks_;
};

/// fruitlets.csv, what the planner believed at the end of a session, one
/// track a row: fruitlet,x,y,z,radius_m,best_visible,views.
void writeFruitletsCsv(const std::filesystem::path& file, const std::vector<FruitletTrack>& tracks);
/// Reads it back (fvp-plan --fruitlets); fvp::Error naming the file, row and
/// column on a missing column, a non-finite number, a radius <= 0, a
/// best_visible outside [0, 1] or fewer than 1 view.
std::vector<FruitletTrack> readFruitletsCsv(const std::filesystem::path& file);

/// The share of the disc that a fruitlet of radius `radius` projects to at
/// `depth` which a mask of `pixels` pixels covers: 1 for a whole view, less
/// when part of the fruitlet is hidden or outside the image. Counted, not
/// overlapped: a centre estimate a few millimetres off does not lower it.
inline double maskCoverage(int pixels, double depth, double radius, const StereoCamera& camera) {
  const double rho = camera.fx() * radius / depth;
  if (!(rho > 0)) return 0;
  return std::min(1.0, pixels / (M_PI * rho * rho));
}

}  // namespace fvp
