#include <array>
#include <cmath>
#include <cstdint>
#include <fvp/core/error.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {
namespace {

const std::array<cv::Scalar, 8> kClusterColours{{{0, 0, 255},
                                                 {0, 255, 0},
                                                 {255, 0, 0},
                                                 {0, 255, 255},
                                                 {255, 0, 255},
                                                 {255, 255, 0},
                                                 {0, 128, 255},
                                                 {255, 128, 128}}};

void drawTag(cv::Mat& canvas, const TagDetection& tag) {
  std::vector<cv::Point> outline;
  for (const auto& c : tag.corners)
    outline.emplace_back(static_cast<int>(std::lround(c.x())),
                         static_cast<int>(std::lround(c.y())));
  cv::polylines(canvas, outline, true, cv::Scalar(0, 255, 0), 3, cv::LINE_AA);
  cv::putText(canvas, "tag " + std::to_string(tag.id),
              cv::Point(static_cast<int>(tag.center.x()), static_cast<int>(tag.center.y())),
              cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(0, 255, 0), 2, cv::LINE_AA);
}

void drawDetections(cv::Mat& canvas, const cv::Mat& mask, const TargetResult& result) {
  for (std::size_t i = 0; i < result.fruitlets.size(); ++i) {
    const int cluster = result.clusters.assignment[i];
    const cv::Mat region = mask == result.fruitlets[i].detection;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const int thickness = cluster == result.target ? 3 : 1;
    cv::drawContours(canvas, contours, -1, kClusterColours[cluster % kClusterColours.size()],
                     thickness, cv::LINE_AA);
  }
}

// The sphere's silhouette: the circle where the viewing cone touches it.
void drawSphere(cv::Mat& canvas, const Pose& camera_pose, const StereoCamera& camera,
                const AttentionRegion& region) {
  const Eigen::Vector3d c = camera_pose.inverse() * region.center;
  const double d = c.norm(), r = region.radius;
  if (d <= r || c.z() <= 0) return;  // camera inside the sphere or behind it
  const Eigen::Vector3d axis = c / d;
  const Eigen::Vector3d rim_centre = c * (1.0 - r * r / (d * d));
  const double rim_radius = r * std::sqrt(d * d - r * r) / d;
  Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  std::vector<cv::Point> outline;
  for (int k = 0; k < 90; ++k) {
    const double a = 2.0 * M_PI * k / 90;
    const Eigen::Vector3d p = rim_centre + rim_radius * (std::cos(a) * e1 + std::sin(a) * e2);
    if (p.z() <= 0) return;
    const Eigen::Vector2d px = camera.project(p);
    outline.emplace_back(static_cast<int>(std::lround(px.x())),
                         static_cast<int>(std::lround(px.y())));
  }
  cv::polylines(canvas, outline, true, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
}

}  // namespace

cv::Mat drawTargetPreview(const cv::Mat& left, const cv::Mat& mask, const Pose& camera_pose,
                          const StereoCamera& camera, const TargetResult& result) {
  if (left.type() != CV_8UC3) throw Error("preview: image must be 8-bit BGR");
  cv::Mat canvas = left.clone();
  drawDetections(canvas, mask, result);
  drawTag(canvas, result.tag);
  drawSphere(canvas, camera_pose, camera, result.region);
  return canvas;
}

}  // namespace fvp
