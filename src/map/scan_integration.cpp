// DualMap::insert: one scan into the map with OctoMap's insertPointCloud
// semantics; in dual mode each dense map walks only its own part of every ray.

#include <fvp/core/error.hpp>
#include <fvp/map/dual_map.hpp>
#include <limits>
#include <utility>
#include <vector>

#include "key_set.hpp"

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

/// The parts of a ray each map of the dual map walks, with the margins that
/// make them cover every voxel it owns (kOwned: fine voxels whose cube touches
/// the sphere, coarse voxels whose cube reaches outside it) that the ray
/// touches: any point of a voxel lies within sqrt(3) * resolution of any other.
class Ownership {
 public:
  Ownership(const AttentionRegion& attention, double fine_resolution, double coarse_resolution)
      : center_(attention.center),
        fine_walk_radius_(attention.radius + 2.0 * fine_resolution),
        coarse_hole_radius_(attention.radius - 2.0 * coarse_resolution) {}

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
  double fine_walk_radius_, coarse_hole_radius_;
};

/// Free keys of the whole `ray` in `tree` (single modes).
void collectFree(const RoiOcTree& tree, const detail::WalkRay& ray, detail::KeySet& free) {
  detail::walkKeys(tree, ray, detail::WalkEnd::OctoMapScan, 0.0, kUnbounded,
                   [&](const octomap::OcTreeKey& key, double) {
                     free.insert(key);
                     return true;
                   });
}

void collectEndpoint(const RoiOcTree& tree, const octomap::point3d& end, bool roi, ScanKeys& keys) {
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(end, key)) return;
  keys.occupied.insert(key);
  if (roi) keys.roi.insert(key);
}

/// OctoMap's insertPointCloud order: free cells that are not occupied, then
/// occupied cells, with the ROI octree's endpoint update.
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

/// Marks the free voxels of `ray` within `intervals` that the map owns.
template <class Lookup>
void markFree(const detail::KeyGrid& grid, const detail::WalkRay& ray, const Intervals& intervals,
              VoxelArrays& voxels, Lookup&& lookup) {
  for (int i = 0; i < intervals.count; ++i) {
    detail::walkKeys(
        grid, ray, detail::WalkEnd::OctoMapScan, intervals.span[i].first, intervals.span[i].second,
        [&](const octomap::OcTreeKey& key, double) {
          const std::ptrdiff_t v = lookup(key);
          if (v >= 0 && (voxels.bits(static_cast<std::size_t>(v)) & voxel_bits::kOwned) != 0) {
            voxels.mark(static_cast<std::size_t>(v), VoxelArrays::kMarkFree);
          }
          return true;
        });
  }
}

template <class Lookup>
void markEndpoint(const detail::KeyGrid& grid, const octomap::point3d& end, bool roi,
                  VoxelArrays& voxels, Lookup&& lookup) {
  octomap::OcTreeKey key;
  if (!grid.coordToKeyChecked(end, key)) return;
  const std::ptrdiff_t v = lookup(key);
  if (v < 0) return;
  voxels.mark(static_cast<std::size_t>(v),
              roi ? VoxelArrays::kMarkHit | VoxelArrays::kMarkRoi : VoxelArrays::kMarkHit);
}

}  // namespace

void DualMap::insert(const LabeledCloud& cloud) {
  if (cloud.roi.size() != cloud.points.size()) {
    throw Error("map insert: " + std::to_string(cloud.roi.size()) + " ROI labels for " +
                std::to_string(cloud.points.size()) + " points");
  }
  if (!cloud.origin.allFinite()) throw Error("map insert: the sensor origin is not finite");
  if (dual()) {
    insertDense(cloud);
  } else {
    insertTree(cloud);
  }
}

void DualMap::insertDense(const LabeledCloud& cloud) {
  const octomap::point3d origin = toPoint3d(cloud.origin);
  const double max_range = config_.max_range > 0 ? config_.max_range : -1.0;
  const Ownership ownership(attention_, fine_grid_.getResolution(), coarse_grid_.getResolution());
  const auto fine_index = [&](const octomap::OcTreeKey& key) { return fine_dense_.index(key); };
  VoxelBlocks::Cursor cursor;
  const auto coarse_bits = [&](const Eigen::Vector3d& c) { return coarseStaticBits(c); };
  const auto coarse_index = [&](const octomap::OcTreeKey& key) {
    return static_cast<std::ptrdiff_t>(coarse_dense_.touch(key, cursor, coarse_grid_, coarse_bits));
  };
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.points[i].allFinite()) continue;
    const auto [end, hit] = rayEnd(origin, toPoint3d(cloud.points[i]), max_range);
    if (!(end == origin)) {
      const detail::WalkRay ray = detail::makeScanRay(origin, end);
      markFree(fine_grid_, ray, ownership.fineIntervals(ray), fine_dense_, fine_index);
      markFree(coarse_grid_, ray, ownership.coarseIntervals(ray), coarse_dense_, coarse_index);
    }
    if (hit) {
      const bool roi = cloud.roi[i] != 0;
      markEndpoint(fine_grid_, end, roi, fine_dense_, fine_index);
      markEndpoint(coarse_grid_, end, roi, coarse_dense_, coarse_index);
    }
  }
  fine_dense_.applyMarks(model_);
  coarse_dense_.applyMarks(model_);
  invalidateTrees();
}

void DualMap::insertTree(const LabeledCloud& cloud) {
  const octomap::point3d origin = toPoint3d(cloud.origin);
  const double max_range = config_.max_range > 0 ? config_.max_range : -1.0;
  ScanKeys keys;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.points[i].allFinite()) continue;
    const auto [end, hit] = rayEnd(origin, toPoint3d(cloud.points[i]), max_range);
    if (!(end == origin)) {
      collectFree(*fine_, detail::makeScanRay(origin, end), keys.free);
    }
    if (hit) collectEndpoint(*fine_, end, cloud.roi[i] != 0, keys);
  }
  applyUpdates(*fine_, keys);
}

}  // namespace fvp
