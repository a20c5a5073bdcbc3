#pragma once
// Voxel traversal along a ray (Amanatides-Woo 3D DDA), written so that a walk
// restricted to a parameter interval [ta, tb] visits exactly the keys that
// OctoMap's computeRayKeys(origin, end) visits there: the same ray (float
// origin, normalised float direction, float length, all held exactly in
// doubles), the same voxel borders, the same tie-breaking and the same
// stopping rules. The dual map relies on this to update each tree exactly as
// a plain OctoMap tree given the whole ray would be, while walking only its
// own part of the ray. Header of the map module's cores (the dense map walks
// its rays inline); not a stable API.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

// clang-format off
#include <octomap/octomap_types.h>
#include <octomap/OcTreeKey.h>  // uses std::uint16_t without including <cstdint>
// clang-format on

namespace fvp::detail {

/// OctoMap's key arithmetic of a tree of `resolution` and depth 16, without
/// the tree: the same float-free formulas as OcTreeBaseImpl's coordToKey,
/// coordToKeyChecked and keyToCoord, so keys and centres are bit-identical.
class KeyGrid {
 public:
  explicit KeyGrid(double resolution) : resolution_(resolution), factor_(1.0 / resolution) {}

  double getResolution() const { return resolution_; }
  octomap::key_type coordToKey(double c) const {
    return static_cast<octomap::key_type>(static_cast<int>(std::floor(factor_ * c)) + kMaxVal);
  }
  bool coordToKeyChecked(double c, octomap::key_type& key) const {
    const int scaled = static_cast<int>(std::floor(factor_ * c)) + kMaxVal;
    if (scaled < 0 || static_cast<unsigned>(scaled) >= 2u * kMaxVal) return false;
    key = static_cast<octomap::key_type>(scaled);
    return true;
  }
  bool coordToKeyChecked(double x, double y, double z, octomap::OcTreeKey& key) const {
    return coordToKeyChecked(x, key[0]) && coordToKeyChecked(y, key[1]) &&
           coordToKeyChecked(z, key[2]);
  }
  bool coordToKeyChecked(const octomap::point3d& p, octomap::OcTreeKey& key) const {
    return coordToKeyChecked(p.x(), p.y(), p.z(), key);
  }
  double keyToCoord(octomap::key_type key) const {
    return (static_cast<double>(static_cast<int>(key) - kMaxVal) + 0.5) * resolution_;
  }
  Eigen::Vector3d keyCenter(const octomap::OcTreeKey& key) const {
    return {keyToCoord(key[0]), keyToCoord(key[1]), keyToCoord(key[2])};
  }

 private:
  static constexpr int kMaxVal = 32768;  // OctoMap's tree_max_val at depth 16
  double resolution_;
  double factor_;
};

/// Calls f(key) for the keys of the cube [origin, origin + side)^3, z fastest.
template <class F>
void forEachKeyInCube(const octomap::OcTreeKey& origin, unsigned side, F&& f) {
  for (unsigned x = 0; x < side; ++x)
    for (unsigned y = 0; y < side; ++y)
      for (unsigned z = 0; z < side; ++z)
        f(octomap::OcTreeKey(static_cast<octomap::key_type>(origin[0] + x),
                             static_cast<octomap::key_type>(origin[1] + y),
                             static_cast<octomap::key_type>(origin[2] + z)));
}

struct WalkRay {
  double origin[3];
  double end[3];
  double direction[3];  // unit
  double length = 0;

  Eigen::Vector3d originVector() const { return {origin[0], origin[1], origin[2]}; }
  Eigen::Vector3d directionVector() const { return {direction[0], direction[1], direction[2]}; }
};

/// The ray of a scan point exactly as OctoMap computes it (float arithmetic).
inline WalkRay makeScanRay(const octomap::point3d& origin, const octomap::point3d& end) {
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  WalkRay ray;
  for (unsigned i = 0; i < 3; ++i) {
    ray.origin[i] = origin(i);
    ray.end[i] = end(i);
    ray.direction[i] = direction(i);
  }
  ray.length = length;
  return ray;
}

/// A ray in double precision (information gain, queries).
inline WalkRay makeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_direction,
                       double length) {
  WalkRay ray;
  for (int i = 0; i < 3; ++i) {
    ray.origin[i] = origin[i];
    ray.direction[i] = unit_direction[i];
    ray.end[i] = origin[i] + length * unit_direction[i];
  }
  ray.length = length;
  return ray;
}

/// How a walk ends.
enum class WalkEnd {
  OctoMapScan,  // as computeRayKeys: stop before the end key or past `length`
  Interval,     // stop only when a voxel is entered after tb (the end key is walked)
};

/// Calls visit(key, t_enter) for the keys of `tree` along `ray` whose part of
/// the ray overlaps [ta, tb], in order; t_enter is where the ray enters the
/// key's voxel (ta for the first). visit returns false to stop the walk.
/// Returns false when `visit` stopped it.
template <class Tree, class Visit>
bool walkKeys(const Tree& tree, const WalkRay& ray, WalkEnd mode, double ta, double tb,
              Visit&& visit) {
  octomap::OcTreeKey key_origin, key_end;
  if (!tree.coordToKeyChecked(ray.origin[0], ray.origin[1], ray.origin[2], key_origin) ||
      !tree.coordToKeyChecked(ray.end[0], ray.end[1], ray.end[2], key_end)) {
    return true;
  }
  const bool scan = mode == WalkEnd::OctoMapScan;
  if (scan && (key_origin == key_end || ta > ray.length)) return true;  // nothing to walk
  if (ta > tb) return true;
  const double resolution = tree.getResolution();

  octomap::OcTreeKey key = key_origin;
  if (ta > 0) {  // fast-forward to the voxel holding the point at ta
    for (unsigned i = 0; i < 3; ++i)
      key[i] = tree.coordToKey(ray.origin[i] + ta * ray.direction[i]);
    if (scan && key == key_end) return true;
  }
  int step[3];
  double t_max[3];
  double t_delta[3];
  for (unsigned i = 0; i < 3; ++i) {
    const double d = ray.direction[i];
    step[i] = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    if (step[i] != 0) {
      double border = tree.keyToCoord(key[i]);
      border += static_cast<float>(step[i] * resolution * 0.5);  // as OctoMap: float half step
      t_max[i] = (border - ray.origin[i]) / d;
      t_delta[i] = resolution / std::fabs(d);
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  if (scan && ta > 0 && std::min(std::min(t_max[0], t_max[1]), t_max[2]) > ray.length) {
    return true;
  }
  if (!visit(key, ta > 0 ? ta : 0.0)) return false;

  // The loop keeps the DDA state in scalars (registers, not indexed arrays):
  // this walk is the inner loop of scan integration and information gain.
  int kx = key[0], ky = key[1], kz = key[2];
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const int ex = key_end[0], ey = key_end[1], ez = key_end[2];
  const auto leaves_tree = [](int k) { return static_cast<unsigned>(k) > 0xFFFFu; };  // 16 bits
  while (true) {
    double t_enter;
    if (tx < ty && tx < tz) {  // OctoMap's tie-breaking: z, then y, on equal t
      t_enter = tx;
      kx += step[0];
      tx += t_delta[0];
      if (leaves_tree(kx)) return true;
    } else if (!(tx < ty) && ty < tz) {
      t_enter = ty;
      ky += step[1];
      ty += t_delta[1];
      if (leaves_tree(ky)) return true;
    } else {
      t_enter = tz;
      kz += step[2];
      tz += t_delta[2];
      if (leaves_tree(kz)) return true;
    }
    if (scan) {
      if (kx == ex && ky == ey && kz == ez) return true;
      if (std::min(std::min(tx, ty), tz) > ray.length) return true;
    }
    if (t_enter > tb) return true;
    if (!visit(octomap::OcTreeKey(static_cast<octomap::key_type>(kx),
                                  static_cast<octomap::key_type>(ky),
                                  static_cast<octomap::key_type>(kz)),
               t_enter)) {
      return false;
    }
  }
}

}  // namespace fvp::detail
