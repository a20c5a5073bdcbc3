#include <algorithm>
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

}  // namespace

std::vector<DetectionCentroid> detectionCentroids(const cv::Mat& disparity, const cv::Mat& mask,
                                                  const Pose& camera_pose,
                                                  const StereoCamera& camera,
                                                  const std::optional<AttentionRegion>& attention,
                                                  const CentroidOptions& options) {
  if (disparity.type() != CV_32FC1) throw Error("centroids: disparity must be CV_32FC1");
  if (mask.type() == CV_8UC1) {
    cv::Mat wide;
    mask.convertTo(wide, CV_16U);
    return detectionCentroids(disparity, wide, camera_pose, camera, attention, options);
  }
  if (mask.type() != CV_16UC1 || mask.size() != disparity.size())
    throw Error("centroids: mask must be CV_16UC1 or CV_8UC1 of the disparity's size");
  std::map<int, int> pixels;
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint16_t* labels = mask.ptr<std::uint16_t>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (labels[u]) ++pixels[labels[u]];
  }
  std::vector<DetectionCentroid> centroids;
  for (const auto& [label, points] : pointsByLabel(disparity, mask, camera, options)) {
    if (static_cast<int>(points.size()) < options.min_points ||
        points.size() < options.min_valid_fraction * pixels[label])
      continue;
    const double median = medianDepth(points);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& p : points) {
      if (options.max_depth_deviation >= 0 &&
          std::abs(p.z() - median) > options.max_depth_deviation)
        continue;
      const Eigen::Vector3d world = camera_pose * p;
      if (attention && !attention->contains(world)) continue;
      sum += world;
      ++count;
    }
    if (count == 0) continue;
    centroids.push_back({label, sum / count, count});
  }
  return centroids;
}

std::vector<CentroidRow> captureCentroids(const CaptureFolder& capture,
                                          const CentroidOptions& options) {
  std::optional<AttentionRegion> attention;
  if (options.use_attention && capture.hasAttention()) attention = capture.attention();
  std::vector<CentroidRow> rows;
  for (const FrameId id : capture.frames(Stream::Mask)) {
    if (!capture.has(Stream::Disparity, id) || !capture.has(Stream::Pose, id)) continue;
    for (const auto& c : detectionCentroids(capture.disparity(id), capture.mask(id),
                                            capture.pose(id), capture.camera(), attention, options))
      rows.push_back({id, c.detection, c.position, c.points});
  }
  return rows;
}

}  // namespace fvp
