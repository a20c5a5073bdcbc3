#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/perception/centroids.hpp>
#include <map>

#include "depth_edges.hpp"

namespace fvp {
namespace {

// Camera-frame points of each mask label.
std::map<int, std::vector<Eigen::Vector3d>> pointsByLabel(const cv::Mat& disparity,
                                                          const cv::Mat& mask,
                                                          const StereoCamera& camera,
                                                          const CentroidOptions& options) {
  const double focal_baseline = camera.fx() * camera.baseline();
  std::map<int, std::vector<Eigen::Vector3d>> points;
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint16_t* labels = mask.ptr<std::uint16_t>(v);
    const float* disparities = disparity.ptr<float>(v);
    for (int u = 0; u < mask.cols; ++u) {
      if (labels[u] == 0 || !detail::validDisparity(disparities[u])) continue;
      const double depth = focal_baseline / disparities[u];
      if (detail::onDepthEdge(disparity, u, v, depth, focal_baseline, options.discontinuity_abs,
                              options.discontinuity_rel))
        continue;
      points[labels[u]].push_back(camera.unproject(u, v, depth));
    }
  }
  return points;
}

double medianDepth(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> depths;
  depths.reserve(points.size());
  for (const auto& p : points) depths.push_back(p.z());
  const auto middle = depths.begin() + depths.size() / 2;
  std::nth_element(depths.begin(), middle, depths.end());
  return *middle;
}

// Pixel count and spread of a mask label, over all its pixels (with or
// without disparity): the fruitlet's image radius for surface_to_centre.
struct MaskSpread {
  int pixels = 0;
  double su = 0, sv = 0, suu = 0, svv = 0;

  void add(int u, int v) {
    ++pixels;
    su += u;
    sv += v;
    suu += static_cast<double>(u) * u;
    svv += static_cast<double>(v) * v;
  }
  // A uniform disc of radius R has mean squared distance R^2/2 from its centre.
  double radiusPx() const {
    const double mu = su / pixels, mv = sv / pixels;
    return std::sqrt(std::max(0.0, 2 * (suu / pixels - mu * mu + svv / pixels - mv * mv)));
  }
};

std::map<int, MaskSpread> spreadByLabel(const cv::Mat& mask) {
  std::map<int, MaskSpread> spread;
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint16_t* labels = mask.ptr<std::uint16_t>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (labels[u]) spread[labels[u]].add(u, v);
  }
  return spread;
}

// From the mean of the visible surface (camera frame) to the centre of a
// sphere of that image radius: 2r/3 farther along the viewing ray.
Eigen::Vector3d surfaceToCentre(const Eigen::Vector3d& surface_mean, double radius_px,
                                const StereoCamera& camera) {
  const double radius = radius_px * surface_mean.z() / camera.fx();
  return surface_mean + (2.0 / 3.0) * radius * surface_mean.normalized();
}

}  // namespace

std::vector<DetectionCentroid> detectionCentroids(const cv::Mat& disparity, const cv::Mat& mask,
                                                  const Pose& camera_pose,
                                                  const StereoCamera& camera,
                                                  const std::optional<AttentionRegion>& attention,
                                                  const CentroidOptions& options) {
  options.validate();
  if (disparity.type() != CV_32FC1) throw Error("centroids: disparity must be CV_32FC1");
  if (mask.type() == CV_8UC1) {
    cv::Mat wide;
    mask.convertTo(wide, CV_16U);
    return detectionCentroids(disparity, wide, camera_pose, camera, attention, options);
  }
  if (mask.type() != CV_16UC1 || mask.size() != disparity.size())
    throw Error("centroids: mask must be CV_16UC1 or CV_8UC1 of the disparity's size");
  const std::map<int, MaskSpread> spread = spreadByLabel(mask);
  std::vector<DetectionCentroid> centroids;
  for (const auto& [label, points] : pointsByLabel(disparity, mask, camera, options)) {
    if (static_cast<int>(points.size()) < options.min_points ||
        points.size() < options.min_valid_fraction * spread.at(label).pixels)
      continue;
    const double median = medianDepth(points);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();  // camera frame
    int count = 0;
    for (const auto& p : points) {
      if (options.max_depth_deviation >= 0 &&
          std::abs(p.z() - median) > options.max_depth_deviation)
        continue;
      if (attention && !attention->contains(camera_pose * p)) continue;
      sum += p;
      ++count;
    }
    if (count == 0) continue;
    Eigen::Vector3d mean = sum / count;
    const MaskSpread& mask_spread = spread.at(label);
    if (options.surface_to_centre) mean = surfaceToCentre(mean, mask_spread.radiusPx(), camera);
    centroids.push_back(
        {label, camera_pose * mean, count, mask_spread.pixels, mask_spread.radiusPx()});
  }
  return centroids;
}

std::vector<CentroidRow> captureCentroids(const CaptureFolder& capture,
                                          const CentroidOptions& options) {
  std::optional<AttentionRegion> attention;
  if (options.use_attention && capture.hasAttention()) attention = capture.attention();
  std::vector<CentroidRow> rows;
  for (const FrameId id : capture.frames(Stream::Mask)) {
    // A masked frame without its disparity or pose is a broken capture, not a
    // frame to skip: the sizes would silently lose its views.
    for (const Stream needed : {Stream::Disparity, Stream::Pose})
      if (!capture.has(needed, id))
        throw Error(capture.path(needed, id), "frame " + frameName(id) + " is missing from " +
                                                  streamName(needed) + " (present in masks)");
    for (const auto& c : detectionCentroids(capture.disparity(id), capture.mask(id),
                                            capture.pose(id), capture.camera(), attention, options))
      rows.push_back({id, c.detection, c.position, c.points});
  }
  return rows;
}

}  // namespace fvp
