#pragma once
// Small hand-made scenes and cameras for the sim tests: with nothing but a few
// fruitlets (or a tag) in view, the analytic truth is complete.

#include <cmath>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/sim/scene.hpp>
#include <optional>

namespace fvp::sim::test {

/// The field camera's focal length and baseline on a smaller, centred image.
inline StereoCamera croppedCamera(int width, int height) {
  return StereoCamera(1740, 1740, (width - 1) / 2.0, (height - 1) / 2.0, width, height, 0.06);
}

/// The field camera scaled down (same field of view).
inline StereoCamera scaledCamera(double scale) {
  return StereoCamera::fieldDefault().scaled(scale);
}

/// A scene with one cluster of the given fruitlets, no branches or leaves, and
/// the tag far out of view (unless `tag_pose` is given).
inline Scene bareScene(const std::vector<Fruitlet>& fruitlets,
                       const std::optional<Pose>& tag_pose = std::nullopt) {
  Scene scene;
  Cluster cluster;
  cluster.id = 0;
  for (std::size_t i = 0; i < fruitlets.size(); ++i) {
    Fruitlet f = fruitlets[i];
    f.id = static_cast<int>(i);
    f.cluster = 0;
    scene.fruitlets.push_back(f);
    cluster.fruitlets.push_back(f.id);
  }
  cluster.spur = fruitlets.empty() ? Eigen::Vector3d::Zero() : fruitlets.front().center;
  scene.clusters.push_back(cluster);
  if (tag_pose) {
    scene.tag.pose = *tag_pose;
  } else {
    scene.tag.pose.translation() = Eigen::Vector3d(0, 50, 0);  // far behind the camera's view
  }
  return scene;
}

inline Fruitlet makeFruitlet(const Eigen::Vector3d& center, const Eigen::Vector3d& radii,
                             const Eigen::Quaterniond& orientation, int color) {
  Fruitlet f;
  f.center = center;
  f.radii = radii;
  f.orientation = orientation;
  f.color = color;
  return f;
}

/// Camera at `eye` looking along +y (the robot's view of the tree), up = z.
inline Pose lookingAlongY(const Eigen::Vector3d& eye) {
  return lookAt(eye, eye + Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
}

/// Independent ray-ellipsoid intersection: nearest positive ray parameter, or
/// nullopt. Ray o + t d with unit d.
inline std::optional<double> rayEllipsoid(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                          const Eigen::Vector3d& center,
                                          const Eigen::Matrix3d& axes,
                                          const Eigen::Vector3d& radii) {
  // Solve sum_i ((axes_i . (o + t d - c)) / r_i)^2 = 1.
  double a = 0, b = 0, c = -1;
  for (int i = 0; i < 3; ++i) {
    const double oi = axes.col(i).dot(o - center) / radii[i];
    const double di = axes.col(i).dot(d) / radii[i];
    a += di * di;
    b += 2 * oi * di;
    c += oi * oi;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return std::nullopt;
  const double t0 = (-b - std::sqrt(disc)) / (2 * a), t1 = (-b + std::sqrt(disc)) / (2 * a);
  if (t0 > 0) return t0;
  if (t1 > 0) return t1;
  return std::nullopt;
}

}  // namespace fvp::sim::test
