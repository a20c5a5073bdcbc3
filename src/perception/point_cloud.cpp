#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/perception/point_cloud.hpp>

#include "depth_edges.hpp"

namespace fvp {

LabeledCloud cloudFromFrame(const cv::Mat& disparity, const cv::Mat& mask, const Pose& camera_pose,
                            const StereoCamera& camera, const CloudOptions& options) {
  options.validate();
  if (disparity.type() != CV_32FC1) throw Error("disparity must be CV_32FC1");
  if (!mask.empty() && (mask.type() != CV_16UC1 || mask.size() != disparity.size()))
    throw Error("mask must be CV_16UC1 of the disparity's size");
  if (options.stride < 1) throw Error("cloud stride must be at least 1");

  LabeledCloud cloud;
  cloud.origin = camera_pose.translation();
  const double focal_baseline = camera.fx() * camera.baseline();
  const double max_range_sq = options.max_range * options.max_range;
  const std::size_t samples =
      static_cast<std::size_t>((disparity.rows + options.stride - 1) / options.stride) *
      ((disparity.cols + options.stride - 1) / options.stride);
  cloud.points.reserve(samples);
  cloud.roi.reserve(samples);
  for (int v = 0; v < disparity.rows; v += options.stride) {
    const float* row = disparity.ptr<float>(v);
    for (int u = 0; u < disparity.cols; u += options.stride) {
      if (!detail::validDisparity(row[u])) continue;
      const double depth = focal_baseline / row[u];
      const Eigen::Vector3d p = camera.unproject(u, v, depth);
      if (p.squaredNorm() > max_range_sq) continue;
      if (detail::onDepthEdge(disparity, u, v, depth, focal_baseline, options.discontinuity_abs,
                              options.discontinuity_rel))
        continue;
      cloud.points.push_back(camera_pose * p);
      cloud.roi.push_back(!mask.empty() && mask.at<std::uint16_t>(v, u) > 0 ? 1 : 0);
    }
  }
  return cloud;
}

LabeledCloud cloudFromFrame(const CaptureFolder& capture, int id, const CloudOptions& options) {
  const cv::Mat mask = capture.has(Stream::Mask, id) ? capture.mask(id) : cv::Mat();
  return cloudFromFrame(capture.disparity(id), mask, capture.pose(id), capture.camera(), options);
}

}  // namespace fvp
