// DualMap::insert: one scan into the map with OctoMap's insertPointCloud
// semantics, each tree walking only its own part of every ray.

#include <fvp/core/error.hpp>
#include <fvp/map/dual_map.hpp>
#include <limits>
#include <utility>
#include <vector>

#include "key_set.hpp"
#include "key_walk.hpp"
#include "sphere_interval.hpp"

namespace fvp {
namespace {

/// One tree's updates of a scan, deduplicated (OctoMap's computeUpdate).
struct ScanKeys {
  detail::KeySet free{1 << 16};
  detail::KeySet occupied{1 << 12};
  detail::KeySet roi{1 << 10};  // occupied keys with at least one ROI point
};

/// Parameter intervals [ta, tb] of a ray that one tree walks.
struct Intervals {
  std::pair<double, double> span[2];
  int count = 0;
  void add(double ta, double tb) {
    if (ta <= tb) span[count++] = {ta, tb};
  }
};

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// Which part of the map a tree owns in dual mode, with the margins that make
/// its ray intervals cover every one of its voxels a ray touches: any point
/// of a voxel lies within sqrt(3) * resolution of any other.
class Ownership {
 public:
  Ownership(const AttentionRegion& attention, double fine_resolution, double coarse_resolution)
      : center_(attention.center),
        radius_(attention.radius),
        fine_half_(0.5 * fine_resolution),
        coarse_half_(0.5 * coarse_resolution),
        fine_walk_radius_(attention.radius + 2.0 * fine_resolution),
        coarse_hole_radius_(attention.radius - 2.0 * coarse_resolution) {}

  /// The fine tree owns the fine voxels whose cube touches the sphere.
  bool fineOwns(const Eigen::Vector3d& voxel_center) const {
    return detail::cubeTouchesBall(voxel_center, fine_half_, center_, radius_);
  }
  /// The coarse tree owns the coarse voxels whose cube reaches outside it.
  bool coarseOwns(const Eigen::Vector3d& voxel_center) const {
    return detail::cubeLeavesBall(voxel_center, coarse_half_, center_, radius_);
  }

  Intervals fineIntervals(const detail::WalkRay& ray) const {
    Intervals out;
    const auto hit = detail::lineSphereInterval(ray.originVector(), ray.directionVector(), center_,
                                                fine_walk_radius_);
    if (hit) out.add(std::max(0.0, hit->first), hit->second);
    return out;
  }
  Intervals coarseIntervals(const detail::WalkRay& ray) const {
    Intervals out;
    const auto hole = detail::lineSphereInterval(ray.originVector(), ray.directionVector(), center_,
                                                 coarse_hole_radius_);
    if (!hole || hole->second <= 0) {
      out.add(0.0, kUnbounded);
    } else {
      if (hole->first > 0) out.add(0.0, hole->first);
      out.add(hole->second, kUnbounded);
    }
    return out;
  }

 private:
  Eigen::Vector3d center_;
  double radius_, fine_half_, coarse_half_, fine_walk_radius_, coarse_hole_radius_;
};

template <class Tree>
Eigen::Vector3d keyCenter(const Tree& tree, const octomap::OcTreeKey& key) {
  return {tree.keyToCoord(key[0]), tree.keyToCoord(key[1]), tree.keyToCoord(key[2])};
}

/// Free keys of `ray` in `tree` within `intervals` that `owns` accepts.
template <class Tree, class Owns>
void collectFree(const Tree& tree, const detail::WalkRay& ray, const Intervals& intervals,
                 const Owns& owns, detail::KeySet& free) {
  for (int i = 0; i < intervals.count; ++i) {
    detail::walkKeys(tree, ray, detail::WalkEnd::OctoMapScan, intervals.span[i].first,
                     intervals.span[i].second, [&](const octomap::OcTreeKey& key, double) {
                       if (owns(keyCenter(tree, key))) free.insert(key);
                       return true;
                     });
  }
}

template <class Tree, class Owns>
void collectEndpoint(const Tree& tree, const octomap::point3d& end, bool roi, const Owns& owns,
                     ScanKeys& keys) {
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(end, key) || !owns(keyCenter(tree, key))) return;
  keys.occupied.insert(key);
  if (roi) keys.roi.insert(key);
}

/// OctoMap's insertPointCloud order: free cells that are not occupied, then
/// occupied cells (ROI octree: with their ROI update).
void applyUpdates(octomap::OcTree& tree, const ScanKeys& keys) {
  keys.free.forEach([&](const octomap::OcTreeKey& key) {
    if (!keys.occupied.contains(key)) tree.updateNode(key, false);
  });
  keys.occupied.forEach([&](const octomap::OcTreeKey& key) { tree.updateNode(key, true); });
}

void applyUpdates(RoiOcTree& tree, const ScanKeys& keys) {
  keys.free.forEach([&](const octomap::OcTreeKey& key) {
    if (!keys.occupied.contains(key)) tree.updateNode(key, false);
  });
  keys.occupied.forEach(
      [&](const octomap::OcTreeKey& key) { tree.integrateEndpoint(key, keys.roi.contains(key)); });
}

/// The end of a scan ray and whether it is a hit, as OctoMap's computeUpdate.
std::pair<octomap::point3d, bool> rayEnd(const octomap::point3d& origin,
                                         const octomap::point3d& point, double max_range) {
  if (max_range < 0.0 || (point - origin).norm() <= max_range) return {point, true};
  const octomap::point3d direction = (point - origin).normalized();
  return {origin + direction * static_cast<float>(max_range), false};
}

// GCC 12 at -O3 (SLP vectorisation) folds a double -> float -> double round
// trip into the identity, which would silently turn OctoMap's float ray into a
// double ray and break the equality with plain OctoMap trees. Rounding through
// a volatile keeps the float.
float roundToFloat(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

octomap::point3d toPoint3d(const Eigen::Vector3d& v) {
  return octomap::point3d(roundToFloat(v.x()), roundToFloat(v.y()), roundToFloat(v.z()));
}

}  // namespace

void DualMap::insert(const LabeledCloud& cloud) {
  if (cloud.roi.size() != cloud.points.size()) {
    throw Error("map insert: " + std::to_string(cloud.roi.size()) + " ROI labels for " +
                std::to_string(cloud.points.size()) + " points");
  }
  if (!cloud.origin.allFinite()) throw Error("map insert: the sensor origin is not finite");
  const octomap::point3d origin = toPoint3d(cloud.origin);
  const double max_range = config_.max_range > 0 ? config_.max_range : -1.0;
  const Ownership ownership(attention_, fine_->getResolution(),
                            coarse_ ? coarse_->getResolution() : 1.0);
  const auto everything = [](const Eigen::Vector3d&) { return true; };
  const auto fine_owns = [&](const Eigen::Vector3d& c) { return ownership.fineOwns(c); };
  const auto coarse_owns = [&](const Eigen::Vector3d& c) { return ownership.coarseOwns(c); };
  Intervals whole_ray;
  whole_ray.add(0.0, kUnbounded);

  ScanKeys fine_keys, coarse_keys;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.points[i].allFinite()) continue;
    const auto [end, hit] = rayEnd(origin, toPoint3d(cloud.points[i]), max_range);
    const bool roi = cloud.roi[i] != 0;
    const bool has_length = !(end == origin);
    const detail::WalkRay ray = has_length ? detail::makeScanRay(origin, end) : detail::WalkRay{};
    if (!coarse_) {
      if (has_length) collectFree(*fine_, ray, whole_ray, everything, fine_keys.free);
      if (hit) collectEndpoint(*fine_, end, roi, everything, fine_keys);
      continue;
    }
    if (has_length) {
      collectFree(*fine_, ray, ownership.fineIntervals(ray), fine_owns, fine_keys.free);
      collectFree(*coarse_, ray, ownership.coarseIntervals(ray), coarse_owns, coarse_keys.free);
    }
    if (hit) {
      collectEndpoint(*fine_, end, roi, fine_owns, fine_keys);
      collectEndpoint(*coarse_, end, roi, coarse_owns, coarse_keys);
    }
  }
  applyUpdates(*fine_, fine_keys);
  if (coarse_) applyUpdates(*coarse_, coarse_keys);
}

}  // namespace fvp
