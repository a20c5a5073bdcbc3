#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/stereo_camera.hpp>

namespace fvp {

StereoCamera::StereoCamera(double fx, double fy, double cx, double cy, int width, int height,
                           double baseline)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), width_(width), height_(height), baseline_(baseline) {
  if (!(fx > 0 && fy > 0)) throw Error("camera: focal length must be positive");
  if (!(baseline > 0)) throw Error("camera: baseline must be positive");
  if (width <= 0 || height <= 0) throw Error("camera: image size must be positive");
}

StereoCamera StereoCamera::fromCameraInfo(const CameraInfo& left, const CameraInfo& right) {
  if (left.width != right.width || left.height != right.height)
    throw Error("camera_info: left and right image sizes differ");
  const auto& pl = left.projection;
  const auto& pr = right.projection;
  if (!(pl[0] > 0) || !(pr[0] > 0)) throw Error("camera_info: projection fx must be positive");
  const double baseline = -pr[3] / pr[0];
  if (!(baseline > 0 && baseline < 100))
    throw Error("camera_info: right projection P[3] must be -fx*baseline, baseline in (0, 100) m");
  return StereoCamera(pl[0], pl[5], pl[2], pl[6], left.width, left.height, baseline);
}

CameraInfo StereoCamera::leftInfo() const {
  CameraInfo info;
  info.camera_name = "left";
  info.width = width_;
  info.height = height_;
  info.camera_matrix = {fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1};
  info.projection = {fx_, 0, cx_, 0, 0, fy_, cy_, 0, 0, 0, 1, 0};
  return info;
}

CameraInfo StereoCamera::rightInfo() const {
  CameraInfo info = leftInfo();
  info.camera_name = "right";
  info.projection[3] = -fx_ * baseline_;
  return info;
}

StereoCamera StereoCamera::fieldDefault() {
  return StereoCamera(1740.0, 1740.0, 719.5, 539.5, 1440, 1080, 0.06);
}

StereoCamera StereoCamera::scaled(double scale) const {
  if (scale == 1.0) return *this;
  const int w = static_cast<int>(std::lround(width_ * scale));
  const int h = static_cast<int>(std::lround(height_ * scale));
  return StereoCamera(fx_ * scale, fy_ * scale, (cx_ + 0.5) * scale - 0.5,
                      (cy_ + 0.5) * scale - 0.5, w, h, baseline_);
}

Eigen::Vector2d StereoCamera::project(const Eigen::Vector3d& p) const {
  return {fx_ * p.x() / p.z() + cx_, fy_ * p.y() / p.z() + cy_};
}

Eigen::Vector3d StereoCamera::unproject(double u, double v, double depth) const {
  return {(u - cx_) / fx_ * depth, (v - cy_) / fy_ * depth, depth};
}

Eigen::Vector3d StereoCamera::ray(double u, double v) const {
  return unproject(u, v, 1.0).normalized();
}

bool StereoCamera::inImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width_ - 0.5 &&
         pixel.y() < height_ - 0.5;
}

}  // namespace fvp
