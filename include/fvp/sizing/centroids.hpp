#pragma once
// Centroids of detections (DESIGN.md section 3 "Centroids"): the mean of a
// mask's valid 3D points in the world frame, keeping only points inside the
// Attention Region when one is given (the authors' code; no other filter).
// fvp/perception/centroids.hpp has a variant that also drops depth-edge and
// off-median points; sizing keeps this one so that fvp::sizing needs no
// perception.

#include <Eigen/Core>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fvp {

struct MaskCentroid {
  int detection = 0;                                   // mask label
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, metres
  int points = 0;                                      // 3D points averaged
};

/// One centroid per label of `labels` (CV_16UC1 or CV_8UC1, 0 = background)
/// that has at least one valid point, ascending by label. A pixel is valid when
/// its disparity (CV_32FC1, same size) is finite and > 0; its 3D point is the
/// left-camera point at depth fx*b/d, moved to the world by `camera_to_world`.
/// With `attention`, points outside the region are left out. Throws fvp::Error
/// when the image types or sizes disagree.
std::vector<MaskCentroid> maskCentroids(
    const cv::Mat& disparity, const cv::Mat& labels, const StereoCamera& camera,
    const Pose& camera_to_world, const std::optional<AttentionRegion>& attention = std::nullopt);

}  // namespace fvp
