#pragma once
// Where a line meets a sphere, and how an axis-aligned voxel sits relative to
// one. (Private header of the map module.)

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace fvp::detail {

/// The parameters t0 <= t1 where origin + t * direction (unit) is inside the
/// sphere, or nothing when the line misses it.
inline std::optional<std::pair<double, double>> lineSphereInterval(const Eigen::Vector3d& origin,
                                                                   const Eigen::Vector3d& direction,
                                                                   const Eigen::Vector3d& center,
                                                                   double radius) {
  if (radius <= 0) return std::nullopt;
  const Eigen::Vector3d oc = origin - center;
  const double b = oc.dot(direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  return std::make_pair(-b - s, -b + s);
}

/// Whether the cube (centre, half edge) touches the ball.
inline bool cubeTouchesBall(const Eigen::Vector3d& cube_center, double half,
                            const Eigen::Vector3d& center, double radius) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max(0.0, std::fabs(cube_center[i] - center[i]) - half);
    d2 += gap * gap;
  }
  return d2 <= radius * radius;
}

/// Whether part of the cube lies outside the ball (its farthest corner does).
inline bool cubeLeavesBall(const Eigen::Vector3d& cube_center, double half,
                           const Eigen::Vector3d& center, double radius) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double far = std::fabs(cube_center[i] - center[i]) + half;
    d2 += far * far;
  }
  return d2 > radius * radius;
}

}  // namespace fvp::detail
