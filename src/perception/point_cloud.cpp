#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/perception/point_cloud.hpp>

#include <cmath>

namespace fvp {
namespace {

bool validDisparity(float d) { return std::isfinite(d) && d > 0.0f; }

// True when some valid 8-neighbour of (u, v) is at a depth farther from
// `depth` than the allowed jump.
bool onDepthEdge(const cv::Mat& disparity, int u, int v, double depth, double focal_baseline,
                 const CloudOptions& options) {
  const double allowed = options.discontinuity_abs + options.discontinuity_rel * depth;
  for (int dv = -1; dv <= 1; ++dv) {
    const int y = v + dv;
    if (y < 0 || y >= disparity.rows) continue;
    const float* row = disparity.ptr<float>(y);
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du;
      if ((du == 0 && dv == 0) || x < 0 || x >= disparity.cols) continue;
      if (!validDisparity(row[x])) continue;
      if (std::abs(focal_baseline / row[x] - depth) > allowed) return true;
    }
  }
  return false;
}

}  // namespace

FrameCloud cloudFromFrame(const cv::Mat& disparity, const cv::Mat& mask, const Pose& camera_pose,
                          const StereoCamera& camera, const CloudOptions& options) {
  if (disparity.type() != CV_32FC1) throw Error("disparity must be CV_32FC1");
  if (!mask.empty() && (mask.type() != CV_16UC1 || mask.size() != disparity.size()))
    throw Error("mask must be CV_16UC1 of the disparity's size");
  if (options.stride < 1) throw Error("cloud stride must be at least 1");

  FrameCloud cloud;
  cloud.origin = camera_pose.translation();
  const double focal_baseline = camera.fx() * camera.baseline();
  const double max_range_sq = options.max_range * options.max_range;
  const bool check_edges = options.discontinuity_abs >= 0.0;
  for (int v = 0; v < disparity.rows; v += options.stride) {
    const float* row = disparity.ptr<float>(v);
    for (int u = 0; u < disparity.cols; u += options.stride) {
      if (!validDisparity(row[u])) continue;
      const double depth = focal_baseline / row[u];
      const Eigen::Vector3d p = camera.unproject(u, v, depth);
      if (p.squaredNorm() > max_range_sq) continue;
      if (check_edges && onDepthEdge(disparity, u, v, depth, focal_baseline, options)) continue;
      cloud.points.push_back(camera_pose * p);
      cloud.roi.push_back(!mask.empty() && mask.at<std::uint16_t>(v, u) > 0 ? 1 : 0);
    }
  }
  return cloud;
}

FrameCloud cloudFromFrame(const CaptureFolder& capture, int id, const CloudOptions& options) {
  const cv::Mat mask = capture.has(Stream::Mask, id) ? capture.mask(id) : cv::Mat();
  return cloudFromFrame(capture.disparity(id), mask, capture.pose(id), capture.camera(), options);
}

}  // namespace fvp
