#pragma once
// Test helper: an image of an AprilTag at a known pose, rendered by ray
// casting the tag's bitmap (libapriltag's own, via fvp::tagBitmap).

#include <cmath>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/perception/apriltag.hpp>
#include <opencv2/core.hpp>

namespace fvp::test {

// Renders the tag (fvp tag frame: x right, y up, z out of the face) at
// `tag_in_camera` over `image` (default mid grey), 3x3 supersampled.
inline cv::Mat renderTag(const StereoCamera& camera, const Pose& tag_in_camera, int id,
                         double size_m, cv::Mat image = cv::Mat()) {
  const TagBitmap tag = tagBitmap("tag36h11", id);
  const cv::Mat& bitmap = tag.cells;
  const double cell = size_m / tag.width_at_border;
  const double half = bitmap.cols / 2.0;
  const Pose camera_in_tag = tag_in_camera.inverse();
  if (image.empty())
    image = cv::Mat(camera.height(), camera.width(), CV_8UC3, cv::Scalar(128, 128, 128));
  image = image.clone();
  for (int v = 0; v < camera.height(); ++v)
    for (int u = 0; u < camera.width(); ++u) {
      double sum = 0;
      int hits = 0;
      for (int sv = -1; sv <= 1; ++sv)
        for (int su = -1; su <= 1; ++su) {
          const Eigen::Vector3d ray =
              camera_in_tag.linear() * camera.unproject(u + su / 3.0, v + sv / 3.0, 1.0);
          const Eigen::Vector3d origin = camera_in_tag.translation();
          double value = -1;  // background: keep the image
          if (std::abs(ray.z()) > 1e-12) {
            const double t = -origin.z() / ray.z();
            const Eigen::Vector3d hit = origin + t * ray;
            const int col = static_cast<int>(std::floor(hit.x() / cell + half));
            const int row = static_cast<int>(std::floor(half - hit.y() / cell));
            if (t > 0 && col >= 0 && row >= 0 && col < bitmap.cols && row < bitmap.rows)
              value = bitmap.at<uint8_t>(row, col) > 127 ? 230 : 25;
          }
          sum += value < 0 ? image.at<cv::Vec3b>(v, u)[1] : value;
          hits += value >= 0;
        }
      if (hits == 0) continue;
      const auto grey = static_cast<uint8_t>(sum / 9.0);
      image.at<cv::Vec3b>(v, u) = cv::Vec3b(grey, grey, grey);
    }
  return image;
}

}  // namespace fvp::test
