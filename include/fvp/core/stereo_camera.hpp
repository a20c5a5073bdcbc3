#pragma once
// Rectified pinhole stereo camera: the left camera's intrinsics and the
// baseline to the right one. Coordinates are in the left optical frame
// (x right, y down, z forward), metres; pixels have (0,0) at the centre of the
// top-left pixel, as in OpenCV and ROS.

#include <Eigen/Core>
#include <array>
#include <string>

namespace fvp {

/// The fields of a ROS camera_info YAML (camera_calibration_parsers format).
struct CameraInfo {
  std::string camera_name = "camera";
  int width = 0;
  int height = 0;
  std::array<double, 9> camera_matrix{};  // K, row-major
  std::string distortion_model = "plumb_bob";
  std::array<double, 5> distortion{};                              // D (rectified images: zeros)
  std::array<double, 9> rectification{1, 0, 0, 0, 1, 0, 0, 0, 1};  // R
  std::array<double, 12> projection{};                             // P, row-major 3x4
};

class StereoCamera {
 public:
  StereoCamera() = default;
  StereoCamera(double fx, double fy, double cx, double cy, int width, int height, double baseline);

  /// From a rectified left/right camera_info pair: intrinsics from the left P,
  /// baseline = -P_right[3] / P_right[0]. Throws fvp::Error when the pair is
  /// inconsistent (sizes differ, non-positive focal length or baseline).
  static StereoCamera fromCameraInfo(const CameraInfo& left, const CameraInfo& right);
  /// The camera_info pair this camera corresponds to.
  CameraInfo leftInfo() const;
  CameraInfo rightInfo() const;

  /// The simulated default, after the field camera's published calibration:
  /// 1440x1080, fx = fy = 1740 px, baseline 0.06 m.
  static StereoCamera fieldDefault();
  /// The same camera with images scaled by `scale` (focal lengths and
  /// principal point scaled about pixel edges; the baseline unchanged), for
  /// quick runs and tests at lower resolution.
  StereoCamera scaled(double scale) const;

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double baseline() const { return baseline_; }

  /// Pixel of a point in the left optical frame (z must be > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& point) const;
  /// Point at depth z (metres) behind pixel (u, v).
  Eigen::Vector3d unproject(double u, double v, double depth) const;
  /// Unit ray direction through pixel (u, v).
  Eigen::Vector3d ray(double u, double v) const;
  double depthFromDisparity(double disparity) const { return fx_ * baseline_ / disparity; }
  double disparityFromDepth(double depth) const { return fx_ * baseline_ / depth; }
  bool inImage(const Eigen::Vector2d& pixel) const;

 private:
  double fx_ = 0, fy_ = 0, cx_ = 0, cy_ = 0;
  int width_ = 0, height_ = 0;
  double baseline_ = 0;
};

}  // namespace fvp
