#pragma once
// Evenly spread directions on a spherical cap (a "partial Fibonacci sphere"):
// the golden-angle spiral with equal-area spacing in height, so that every
// point covers the same solid angle of the cap.

#include <Eigen/Core>
#include <vector>

namespace fvp {

/// `count` unit vectors on the cap of half-angle `half_angle` (radians, in
/// (0, pi]) around `axis` (need not be unit). Point i sits at polar angle
/// acos(1 - (1 - cos half_angle) * (i + 0.5) / count) from the axis and
/// azimuth i * golden_angle + `phase`, so the spiral runs from the pole
/// outward; a different phase rotates the whole set about the axis.
std::vector<Eigen::Vector3d> fibonacciCap(int count, const Eigen::Vector3d& axis, double half_angle,
                                          double phase = 0.0);

/// A direction drawn uniformly (by solid angle) on the same cap from two
/// uniform numbers in [0, 1).
Eigen::Vector3d capDirection(const Eigen::Vector3d& axis, double half_angle, double u1, double u2);

/// Two unit vectors completing `axis` (normalised) to a right-handed
/// orthonormal frame: columns (e1, e2, axis).
Eigen::Matrix3d frameAround(const Eigen::Vector3d& axis);

}  // namespace fvp
