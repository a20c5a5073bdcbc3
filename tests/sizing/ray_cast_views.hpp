#pragma once
// Views of ellipsoid fruitlets ray-cast analytically through a pinhole
// camera (camera frame: x right, y down, z forward, metres), with an optional
// leaf in front: a plane z = leaf_depth covering the side n . (x, y) > offset
// of a straight edge. Labels (CV_16UC1) hold each fruitlet's index + 1 where
// it is the nearest surface; disparity (CV_32FC1) is that of the nearest
// surface, the background a wall at wall_depth.

#include <Eigen/Dense>
#include <cmath>
#include <fvp/core/stereo_camera.hpp>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fvp::testing {

struct Ellipsoid {
  Eigen::Vector3d centre;
  Eigen::Vector3d semi_axes;  // metres, along the columns of `axes`
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

struct Leaf {
  double depth = 0;
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // in the leaf plane, unit
  double offset = 0;                                  // metres
};

struct RayCastView {
  cv::Mat labels, disparity;
};

// The nearest depth at which the ray (x, y, 1) t meets the ellipsoid.
inline std::optional<double> hitDepth(const Ellipsoid& e, const Eigen::Vector3d& ray) {
  const Eigen::Vector3d scale = e.semi_axes.cwiseInverse();
  const Eigen::Vector3d d = scale.asDiagonal() * (e.axes.transpose() * ray);
  const Eigen::Vector3d o = scale.asDiagonal() * (e.axes.transpose() * -e.centre);
  const double a = d.squaredNorm(), b = 2 * d.dot(o), c = o.squaredNorm() - 1;
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) return std::nullopt;
  const double t = (-b - std::sqrt(discriminant)) / (2 * a);
  return t > 0 ? std::optional<double>(t) : std::nullopt;
}

inline RayCastView rayCast(const StereoCamera& camera, const std::vector<Ellipsoid>& fruitlets,
                           const std::optional<Leaf>& leaf = std::nullopt,
                           double wall_depth = 1.0) {
  RayCastView view{cv::Mat::zeros(camera.height(), camera.width(), CV_16UC1),
                   cv::Mat(camera.height(), camera.width(), CV_32FC1)};
  for (int row = 0; row < camera.height(); ++row)
    for (int col = 0; col < camera.width(); ++col) {
      const Eigen::Vector3d ray((col - camera.cx()) / camera.fx(),
                                (row - camera.cy()) / camera.fy(), 1.0);
      double depth = wall_depth;
      int label = 0;
      for (std::size_t i = 0; i < fruitlets.size(); ++i) {
        const std::optional<double> t = hitDepth(fruitlets[i], ray);
        if (t && *t < depth) {
          depth = *t;
          label = static_cast<int>(i) + 1;
        }
      }
      if (leaf && leaf->depth < depth &&
          leaf->normal.dot(leaf->depth * ray.head<2>()) > leaf->offset) {
        depth = leaf->depth;
        label = 0;
      }
      view.labels.at<std::uint16_t>(row, col) = static_cast<std::uint16_t>(label);
      view.disparity.at<float>(row, col) = static_cast<float>(camera.disparityFromDepth(depth));
    }
  return view;
}

}  // namespace fvp::testing
