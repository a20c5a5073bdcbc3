#pragma once
// Fruitlet centroids (docs/design.md#centroids): the mean of a
// detection's valid 3D points (world frame), keeping only points inside the
// Attention Region when one is given, then moved from the visible surface to
// the fruitlet's centre (see CentroidOptions::surface_to_centre). Both the
// target-cluster extraction and sizing (centroids.csv) use these.

#include <Eigen/Core>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/io/tables.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fvp {

class CaptureFolder;

struct CentroidOptions {
  /// captureCentroids: keep only points inside attention.yaml's region (when
  /// the folder has one).
  bool use_attention = true;
  /// Depth-edge points are left out (see CloudOptions): their depth is a
  /// stereo blend of the fruitlet and what lies behind it.
  double discontinuity_abs = 0.004;
  double discontinuity_rel = 0.02;
  /// Points farther than this from the detection's median depth are left
  /// out (metres; negative, down to -1, keeps all): background leaking into a mask.
  double max_depth_deviation = 0.015;
  /// A detection with fewer valid points than `min_points`, or than
  /// `min_valid_fraction` of its pixels, has no centroid: where stereo
  /// failed over most of a mask, the few points left are mostly mismatches
  /// (on simulator captures such detections lay 8-17 cm from their fruitlet).
  int min_points = 20;
  double min_valid_fraction = 0.3;
  /// The mean of the visible points lies in front of the fruitlet's centre:
  /// for a sphere of radius r sampled on the pixel grid, the visible surface
  /// is a near-hemisphere whose mean depth is 2r/3 short of the centre. So the
  /// mean is moved 2r/3 away from the camera along its viewing ray, with r
  /// from the mask's spread (a disc of radius R has mean squared pixel
  /// distance R^2/2 from its centre). Without it, the positions of a fruitlet
  /// seen from one side are off by ~3 mm toward the cameras (the paper keeps
  /// the plain mean: false; docs/design.md#centroids-at-the-fruitlet-centre).
  bool surface_to_centre = true;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void CentroidOptions::validate() const {
  requireOption("CentroidOptions", "discontinuity_abs", discontinuity_abs, Range::closed(-1, 1));
  requireOption("CentroidOptions", "discontinuity_rel", discontinuity_rel, Range::nonNegative(1));
  requireOption("CentroidOptions", "max_depth_deviation", max_depth_deviation,
                Range::closed(-1, 10));
  requireOption("CentroidOptions", "min_points", min_points, Range::closed(1, 1e8));
  requireOption("CentroidOptions", "min_valid_fraction", min_valid_fraction, Range::closed(0, 1));
}

struct DetectionCentroid {
  int detection = 0;                                   // mask label
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame
  int points = 0;                                      // 3D points averaged
  int pixels = 0;                                      // mask pixels, with or without disparity
  double radius_px = 0;  // image radius from the mask's spread (see surface_to_centre)
};

/// One centroid per label of `mask` (CV_16UC1 or CV_8UC1, 0 = background)
/// with enough valid points, ascending label. A pixel is valid when its
/// disparity (CV_32FC1, same size) is finite and > 0. fvp::Error when the
/// image types or sizes disagree.
std::vector<DetectionCentroid> detectionCentroids(
    const cv::Mat& disparity, const cv::Mat& mask, const Pose& camera_pose,
    const StereoCamera& camera, const std::optional<AttentionRegion>& attention = std::nullopt,
    const CentroidOptions& options = {});

/// The rows of centroids.csv for every frame of a capture folder with a mask,
/// a disparity and a pose (frame, detection ascending).
std::vector<CentroidRow> captureCentroids(const CaptureFolder& capture,
                                          const CentroidOptions& options = {});

}  // namespace fvp
