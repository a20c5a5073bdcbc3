#pragma once
// Fruitlet instance segmentation of simulated images (docs/design.md#segmentation):
// each pixel goes to the nearest palette colour in HSV when within a
// threshold; the pixels of one colour are split into instances by DBSCAN on
// their 3D points (fruitlets of one colour in different clusters are far
// apart in space even when near in the image); small masks are dropped.

#include <fvp/core/option_check.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>

namespace fvp {

struct SegmentationOptions {
  double hsv_threshold = 0.15;  // max hsvDistance to the nearest palette colour
  /// hsvDistance's weight of value (brightness). Shading (the flash falls off
  /// towards a fruitlet's rim and onto shadowed fruitlets) changes value far
  /// more than hue or saturation: on four simulator frames (two scenes) a
  /// weight of 1 keeps 71 % of the true fruitlet pixels, 0.5 93 %, 0.25 98 %
  /// with about 100 false pixels per 1440x1080 image (bark stays out).
  double value_weight = 0.25;
  double dbscan_eps = 0.01;  // metres
  int dbscan_min_samples = 20;
  int min_mask_pixels = 100;  // smaller instances are dropped
  /// Points on depth edges (see CloudOptions) are not clustered: stereo
  /// smears them between foreground and background, where they would form
  /// spurious instances. They, and pixels without disparity, then take the
  /// instance of the nearest clustered pixel of their colour region. A colour
  /// region with no clustered pixel at all (no disparity there, e.g. closer
  /// than the SGBM range) becomes one instance per 4-connected component.
  double discontinuity_abs = 0.004;
  double discontinuity_rel = 0.02;
  /// How far (4-connected steps) an instance grows into pixels without
  /// disparity: enough for slivers along its rim, not so far that a fruitlet
  /// absorbs a touching one of its colour that has no disparity (unbounded
  /// growth gave a 63 x 47 px mask around two overlapping yellow fruitlets,
  /// sized 9 % over the front one). A hole it encloses joins it whatever its
  /// size; what else stays unreached becomes instances of its own, as below.
  int max_growth_px = 2;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void SegmentationOptions::validate() const {
  requireOption("SegmentationOptions", "hsv_threshold", hsv_threshold, Range::positive(10));
  requireOption("SegmentationOptions", "value_weight", value_weight, Range::nonNegative(100));
  requireOption("SegmentationOptions", "dbscan_eps", dbscan_eps, Range::positive(10));
  requireOption("SegmentationOptions", "dbscan_min_samples", dbscan_min_samples,
                Range::closed(1, 1000000));
  requireOption("SegmentationOptions", "min_mask_pixels", min_mask_pixels, Range::closed(0, 1e8));
  requireOption("SegmentationOptions", "discontinuity_abs", discontinuity_abs,
                Range::closed(-1, 1));
  requireOption("SegmentationOptions", "discontinuity_rel", discontinuity_rel,
                Range::nonNegative(1));
  requireOption("SegmentationOptions", "max_growth_px", max_growth_px, Range::closed(0, 100));
}

/// Per-pixel palette index (0..5) of a BGR image, 255 where no palette colour
/// is within the threshold. CV_8UC1.
cv::Mat classifyPalette(const cv::Mat& bgr, double hsv_threshold, double value_weight = 1.0);

/// Instance labels (CV_16UC1, 0 = background, 1..k) of a BGR left image with
/// its disparity (CV_32FC1, invalid = 0). Labels are numbered by palette
/// colour, then by cluster order, consecutively.
cv::Mat segmentFruitlets(const cv::Mat& bgr, const cv::Mat& disparity, const StereoCamera& camera,
                         const SegmentationOptions& options = {});

}  // namespace fvp
