#pragma once
// The target cluster and its Attention Region (docs/design.md#target-cluster): fruitlet
// centroids of one image become unit impulses in a 3D grid smoothed by a
// Gaussian; the density's local maxima are cluster centres; each fruitlet
// goes to the nearest centre; the centre nearest the AprilTag is the target;
// a sphere around its fruitlets is the Attention Region.

#include <Eigen/Core>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/perception/apriltag.hpp>
#include <fvp/perception/centroids.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace fvp {

struct DensityOptions {
  double resolution = 0.004;  // grid cell edge, metres
  double sigma = 0.02;        // Gaussian standard deviation, metres
  /// Maxima below this fraction of the largest are ignored (numerical ripples).
  double min_relative_peak = 0.05;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void DensityOptions::validate() const {
  requireOption("DensityOptions", "resolution", resolution, Range::closed(1e-4, 1));
  requireOption("DensityOptions", "sigma", sigma, Range::positive(10));
  requireOption("DensityOptions", "min_relative_peak", min_relative_peak, Range::closed(0, 1));
}

struct DensityClusters {
  std::vector<Eigen::Vector3d> centres;  // local maxima, strongest first
  std::vector<double> peaks;             // density at each centre
  std::vector<int> assignment;           // per point: index into centres
};

/// Density-map clustering of points (see the file comment).
DensityClusters densityClusters(const std::vector<Eigen::Vector3d>& points,
                                const DensityOptions& options = {});

struct SphereOptions {
  double default_radius = 0.06;
  double min_radius = 0.05;
  /// Space kept between the sphere's surface and a fruitlet centre: about a
  /// large fruitlet's radius plus centroid error.
  double margin = 0.01;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void SphereOptions::validate() const {
  requireOption("SphereOptions", "default_radius", default_radius,
                Range::positive(kMaxAttentionRadius));
  requireOption("SphereOptions", "min_radius", min_radius, Range::positive(kMaxAttentionRadius));
  requireOption("SphereOptions", "margin", margin, Range::nonNegative(10));
}

/// The sphere around a cluster: centred at the mean of its fruitlet centroids,
/// radius `default_radius`, grown to reach every cluster fruitlet plus
/// `margin`, else shrunk (not below that reach) to keep every other fruitlet
/// `margin` outside, and never below `min_radius`.
AttentionRegion fitAttentionSphere(const std::vector<Eigen::Vector3d>& cluster,
                                   const std::vector<Eigen::Vector3d>& others,
                                   const SphereOptions& options = {});

struct TargetOptions {
  TagOptions tag;
  int tag_id = -1;  // -1: the strongest tag found
  CentroidOptions centroids;
  DensityOptions density;
  SphereOptions sphere;
  /// The target centre must lie within this distance of the tag (metres).
  double max_tag_distance = 0.15;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void TargetOptions::validate() const {
  tag.validate();
  requireOption("TargetOptions", "tag_id", tag_id, Range::closed(-1, 100000));
  centroids.validate();
  density.validate();
  sphere.validate();
  requireOption("TargetOptions", "max_tag_distance", max_tag_distance, Range::positive(100));
}

struct TargetResult {
  TagDetection tag;
  std::vector<DetectionCentroid> fruitlets;  // every detection of the frame
  DensityClusters clusters;                  // over `fruitlets`
  int target = -1;                           // index into clusters.centres
  AttentionRegion region;                    // tag_pose set to the tag's world pose
};

/// Runs the whole extraction on one frame: a BGR left image, its disparity
/// (CV_32FC1) and instance mask (CV_16UC1). Throws fvp::Error when no tag is
/// found or no fruitlet cluster lies near it.
TargetResult findTarget(const cv::Mat& left, const cv::Mat& disparity, const cv::Mat& mask,
                        const Pose& camera_pose, const StereoCamera& camera,
                        const TargetOptions& options = {});

/// findTarget(...).region: what the closed loop needs.
AttentionRegion extractAttentionRegion(const cv::Mat& left, const cv::Mat& disparity,
                                       const cv::Mat& mask, const Pose& camera_pose,
                                       const StereoCamera& camera,
                                       const TargetOptions& options = {});

/// A preview: the image with the tag outline, each detection's outline in its
/// cluster's colour (the target's thicker) and the Attention Region's
/// silhouette.
cv::Mat drawTargetPreview(const cv::Mat& left, const cv::Mat& mask, const Pose& camera_pose,
                          const StereoCamera& camera, const TargetResult& result);

}  // namespace fvp
