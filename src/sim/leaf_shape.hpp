#pragma once
// The shape of a leaf blade, shared by scene generation (clearance checks) and
// the renderer (triangle mesh): an ovate outline with a pointed tip, bent
// along the midrib and cupped across it.

#include <cmath>
#include <fvp/sim/scene.hpp>

namespace fvp::sim {

struct LeafFrame {
  Eigen::Vector3d along, across, normal;  // orthonormal
};

inline LeafFrame leafFrame(const Leaf& leaf) {
  LeafFrame f;
  f.along = leaf.direction.normalized();
  f.normal = (leaf.normal - leaf.normal.dot(f.along) * f.along).normalized();
  f.across = f.normal.cross(f.along);
  return f;
}

/// Half width of the blade at t in [0, 1] along the midrib, as a fraction of
/// the maximum half width: zero at the base and the tip, widest near 40 %.
inline double leafHalfWidth(double t) {
  const double e = 2.0 * std::sqrt(std::max(0.0, t * (1.0 - t)));
  return e * (1.15 - 0.45 * t);
}

/// Point of the blade at t in [0,1] along, s in [-1,1] across.
inline Eigen::Vector3d leafPoint(const Leaf& leaf, const LeafFrame& f, double t, double s) {
  const double half = 0.5 * leaf.width * std::min(1.0, leafHalfWidth(t));
  const double x = s * half;
  const double droop = leaf.curl * leaf.length * t * t;
  const double cup = 0.25 * std::abs(x);  // edges raised toward the normal
  return leaf.base + f.along * (t * leaf.length) + f.across * x + f.normal * (cup - droop);
}

}  // namespace fvp::sim
