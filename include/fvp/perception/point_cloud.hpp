#pragma once
// The point cloud of one frame in the world frame, with a per-point ROI label:
// what the dual map integrates. Built from the frame's disparity, its
// instance mask (ROI = any detection), its camera pose and the stereo camera.

#include <Eigen/Core>
#include <cstdint>
#include <fvp/core/labeled_cloud.hpp>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace fvp {

class CaptureFolder;

struct CloudOptions {
  /// Use every `stride`-th pixel in both directions (1 = all pixels). The
  /// planner integrates many frames, so it subsamples; sizing does not.
  int stride = 1;
  /// Points farther than this from the camera centre are dropped (metres).
  double max_range = 0.6;
  /// A pixel whose depth differs from a valid 8-neighbour by more than
  /// `discontinuity_abs + discontinuity_rel * depth` (metres) lies on a depth
  /// edge, where stereo smears foreground into background ("flying pixels");
  /// it is dropped. A negative `discontinuity_abs` (down to -1) keeps every pixel.
  double discontinuity_abs = 0.004;
  double discontinuity_rel = 0.02;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void CloudOptions::validate() const {
  requireOption("CloudOptions", "stride", stride, Range::closed(1, 10000));
  requireOption("CloudOptions", "max_range", max_range, Range::closed(-1e9, 1e6));
  requireOption("CloudOptions", "discontinuity_abs", discontinuity_abs, Range::closed(-1, 1));
  requireOption("CloudOptions", "discontinuity_rel", discontinuity_rel, Range::nonNegative(1));
}

/// A frame's points with roi 1 where the pixel is in a mask, and the camera
/// centre as origin. `disparity` is CV_32FC1 (invalid = 0 or NaN); `mask` is CV_16UC1 instance
/// labels of the same size, or empty (then no point is ROI); `camera_pose` is
/// left optical frame to world. Throws fvp::Error when sizes disagree.
LabeledCloud cloudFromFrame(const cv::Mat& disparity, const cv::Mat& mask, const Pose& camera_pose,
                            const StereoCamera& camera, const CloudOptions& options = {});

/// The same for frame `id` of a capture folder: its disparity, pose and (when
/// present) mask.
LabeledCloud cloudFromFrame(const CaptureFolder& capture, int id, const CloudOptions& options = {});

}  // namespace fvp
