#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/perception/segmentation.hpp>
#include <fvp/planning/budget.hpp>
#include <fvp/planning/frame_perception.hpp>

namespace fvp {
namespace {

/// Pixel box (clamped to the image) holding the projection of a sphere seen
/// from `pose`; the whole image when the camera is inside or too close.
cv::Rect sphereBox(const StereoCamera& camera, const Pose& pose, const Eigen::Vector3d& center,
                   double radius) {
  const Eigen::Vector3d c = pose.inverse() * center;
  if (c.z() <= radius) return {0, 0, camera.width(), camera.height()};
  const Eigen::Vector2d p = camera.project(c);
  // The silhouette of a sphere lies within radius / sqrt(z^2 - r^2) of its
  // centre's direction; scale by the focal length (a slight over-estimate
  // off-axis is fine: this is a crop).
  const double half = std::max(camera.fx(), camera.fy()) * radius /
                      std::sqrt(c.z() * c.z() - radius * radius) * 1.15;
  const cv::Rect box(
      static_cast<int>(std::floor(p.x() - half)), static_cast<int>(std::floor(p.y() - half)),
      static_cast<int>(std::ceil(2 * half)) + 1, static_cast<int>(std::ceil(2 * half)) + 1);
  return box & cv::Rect(0, 0, camera.width(), camera.height());
}

/// SGBM on the columns the box needs (its own plus the disparity search
/// range to its left), pasted into a full-size disparity.
cv::Mat croppedDisparity(const cv::Mat& left, const cv::Mat& right, const cv::Rect& box,
                         const SgbmOptions& sgbm) {
  cv::Mat full = cv::Mat::zeros(left.size(), CV_32FC1);
  if (box.empty()) return full;
  const int x0 = std::max(0, box.x - sgbm.min_disparity - sgbm.num_disparities);
  const cv::Rect strip(x0, box.y, box.x + box.width - x0, box.height);
  const cv::Mat d = computeDisparity(left(strip), right(strip), sgbm);
  d(cv::Rect(box.x - x0, 0, box.width, box.height)).copyTo(full(box));
  return full;
}

}  // namespace

void FramePerception::focusOn(const AttentionRegion& region, double margin, int min_disparity) {
  focus_ = region;
  focus_->radius += margin;
  // Keep the upper end of the search where it was.
  const int max_disparity = sgbm_.min_disparity + sgbm_.num_disparities;
  const int lo = std::clamp(min_disparity, 0, max_disparity - 16);
  sgbm_.min_disparity = lo;
  sgbm_.num_disparities = 16 * ((max_disparity - lo + 15) / 16);
}

double FramePerception::complete(CameraFrame& frame) const {
  const Stopwatch wall;
  if (frame.disparity.empty()) {
    if (frame.right.empty()) throw Error("frame has neither a disparity nor a right image");
    const cv::Rect all(0, 0, frame.left.cols, frame.left.rows);
    const cv::Rect box =
        focus_ ? sphereBox(camera_, frame.pose, focus_->center, focus_->radius) : all;
    frame.disparity = box == all ? computeDisparity(frame.left, frame.right, sgbm_)
                                 : croppedDisparity(frame.left, frame.right, box, sgbm_);
  }
  if (frame.mask.empty()) frame.mask = segmentFruitlets(frame.left, frame.disparity, camera_);
  return wall.seconds();
}

}  // namespace fvp
