#pragma once
// The planner's map (docs/design.md#dual-map): a coarse OctoMap OcTree
// (1 cm) over the whole scene and a fine ROI octree (3 mm) restricted to the
// Attention Region sphere. Rays, both for integrating scans and for
// information gain, walk the coarse tree outside the sphere and the fine tree
// inside it. The single-map modes of the ablations (SM-FVP-LR/HR, RVP-LR/HR)
// keep one ROI octree over everything behind the same interface.
//
// Which tree owns which voxels (dual mode): the fine tree holds every fine
// voxel whose cube touches the sphere, the coarse tree every coarse voxel
// whose cube reaches outside it. Each is updated exactly as a plain OctoMap
// tree of its resolution given the same rays would be, within its own voxels.
// A query point inside the sphere is answered by the fine tree, one outside by
// the coarse tree.
//
// Storage (dual mode): the two maps are dense voxel blocks (dense_voxels.hpp),
// the fine one over the Attention Region's cube, the coarse one in 16^3 blocks
// allocated on first touch, holding exactly the leaf values the OctoMap trees
// would hold. The OctoMap trees of the dual mode (coarseTree(), roiTree()) are
// built from them on demand, for map files and viewers. The single-map modes
// keep one OctoMap ROI octree, as the paper's ablations do.

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <functional>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/labeled_cloud.hpp>
#include <fvp/map/dense_voxels.hpp>
#include <fvp/map/key_walk.hpp>
#include <fvp/map/roi_octree.hpp>
#include <fvp/map/sphere_interval.hpp>
#include <fvp/map/voxel_state.hpp>
#include <limits>
#include <memory>
#include <string>

namespace fvp {

enum class MapMode {
  Dual,          // coarse OcTree + fine ROI octree inside the Attention Region
  SingleCoarse,  // one ROI octree at coarse_resolution over everything
  SingleFine,    // one ROI octree at fine_resolution over everything
};

/// "dual", "single_coarse", "single_fine".
const char* mapModeName(MapMode mode);
/// Inverse of mapModeName; fvp::Error on an unknown name.
MapMode parseMapMode(const std::string& name);

struct MapConfig {
  MapMode mode = MapMode::Dual;
  double coarse_resolution = 0.01;  // metres
  double fine_resolution = 0.003;   // metres
  /// Scan integration range: a point farther than this from the origin only
  /// clears free space up to max_range (OctoMap's maxrange). <= 0: unlimited.
  double max_range = 0.6;
  /// max_range as a distance: infinite when unlimited.
  double rangeLimit() const {
    return max_range > 0 ? max_range : std::numeric_limits<double>::infinity();
  }
  // OctoMap sensor model (its defaults).
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  // ROI sensor model of the ROI octree.
  double roi_prob_hit = 0.7;
  double roi_prob_miss = 0.4;
};

/// One voxel a ray passes through (DualMap::castRay).
struct RayVoxel {
  Eigen::Vector3d center;  // voxel centre, world frame
  double size = 0;         // edge length (the resolution of its tree)
  double t_enter = 0;      // ray parameter (metres from the origin) where it enters
  VoxelState state = VoxelState::Unknown;
  bool in_attention = false;  // its centre lies inside the Attention Region
  bool roi = false;           // ROI voxel (ROI octree only; false in the coarse tree)
  bool fine = false;          // answered by the ROI octree (fine tree, or the single tree)
};

/// One voxel of a ray walk (DualMap::walkRay): its key in the tree that
/// answers for it, and its flags byte (voxel_bits).
struct RayStep {
  octomap::OcTreeKey key;
  double t_enter = 0;
  std::uint8_t bits = 0;
  bool fine = false;

  VoxelState state() const { return voxel_bits::state(bits); }
  bool inAttention() const { return (bits & voxel_bits::kInAttention) != 0; }
  bool roi() const { return (bits & voxel_bits::kRoi) != 0; }
};

class DualMap {
 public:
  explicit DualMap(const AttentionRegion& attention, const MapConfig& config = {});
  ~DualMap();
  DualMap(DualMap&&) noexcept;
  DualMap& operator=(DualMap&&) noexcept;
  DualMap(const DualMap&) = delete;
  DualMap& operator=(const DualMap&) = delete;

  const MapConfig& config() const { return config_; }
  MapMode mode() const { return config_.mode; }
  const AttentionRegion& attention() const { return attention_; }

  /// Integrates one scan with OctoMap's insertPointCloud semantics, per tree:
  /// free along each ray, occupied at its endpoint, rays longer than max_range
  /// clear free space only, keys deduplicated over the scan with occupied
  /// winning over free. ROI log-odds are updated at each endpoint voxel of the
  /// ROI octree: +hit when any point of the scan in that voxel is ROI, else
  /// +miss. Throws fvp::Error when roi and points differ in size.
  void insert(const LabeledCloud& cloud);

  /// Occupancy class at a world point (fine tree inside the sphere, coarse
  /// outside; the single tree in single modes).
  VoxelState state(const Eigen::Vector3d& point) const;
  /// Whether the voxel at `point` is an ROI voxel (ROI octree only: in dual
  /// mode always false outside the sphere).
  bool isRoi(const Eigen::Vector3d& point) const;
  /// Edge length of the voxel that answers for `point`.
  double resolutionAt(const Eigen::Vector3d& point) const;

  /// Walks the ray origin + t * direction (direction normalised here), t in
  /// [0, max_length], through the map voxel by voxel in order (dual mode:
  /// coarse voxels outside the sphere, fine voxels inside), calling `visit`
  /// for each; stops when `visit` returns false or the ray leaves the map.
  void castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_length,
               const std::function<bool(const RayVoxel&)>& visit) const;
  /// castRay's walk, inline: visit(const RayStep&) is called for each voxel
  /// with no indirect call and no tree search (dual mode: one flags load).
  template <class Visit>
  void walkRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_length,
               Visit&& visit) const;

  /// Unknown volume (m^3) inside the Attention Region: voxels of the ROI
  /// octree whose centre is inside the sphere and that were never observed
  /// (no node), the "unobserved voxels" of the paper's IG. A node whose
  /// conflicting evidence (a leaf swaying in the wind: hit, miss, miss) puts it
  /// back in the 0.4-0.6 band is still observed, so this volume never grows.
  double unknownVolumeInAttention() const;

  /// The coarse tree (dual mode), or nullptr in single modes. In dual mode it
  /// is built from the dense blocks on the first call after a change (pruned,
  /// inner nodes updated), so call it for files and viewers, not per voxel;
  /// not safe to call from two threads at once.
  const octomap::OcTree* coarseTree() const;
  /// The ROI octree: the fine tree (dual mode, built as coarseTree()) or the
  /// single tree. To change a map's voxels by hand, build trees and setTrees().
  const RoiOcTree& roiTree() const;

  /// Replaces the map's content by these trees (map files loading, tests).
  /// The trees must match the mode and resolutions of the config; fvp::Error
  /// otherwise. Dual mode: fine nodes outside the Attention Region's cube are
  /// dropped (the dual map never makes them).
  void setTrees(std::unique_ptr<octomap::OcTree> coarse, std::unique_ptr<RoiOcTree> fine);

  /// Occupancy class of the ROI map's voxel at a leaf key: the single tree,
  /// or in dual mode the fine map (unknown outside the Attention Region's cube).
  VoxelState roiMapState(const octomap::OcTreeKey& key) const;
  /// Calls f(key) for the leaf keys of the ROI map's ROI voxels whose centre is
  /// inside the Attention Region (a pruned ROI leaf of the single tree gives
  /// all its leaf keys), in no particular order.
  template <class F>
  void forEachRoiKeyInAttention(F&& f) const;
  /// Calls f(key, log_odds) for every observed voxel of the coarse map (dual
  /// mode; nothing in single modes), without building the coarse tree.
  template <class F>
  void forEachCoarseVoxel(F&& f) const;

 private:
  bool dual() const { return config_.mode == MapMode::Dual; }
  bool fineAnswers(const Eigen::Vector3d& point) const;
  std::uint8_t attentionBits(const Eigen::Vector3d& center) const {
    return attention_.contains(center) ? voxel_bits::kInAttention : 0;
  }
  std::uint8_t fineStaticBits(const Eigen::Vector3d& center) const;
  std::uint8_t coarseStaticBits(const Eigen::Vector3d& center) const;
  void insertDense(const LabeledCloud& cloud);
  void insertTree(const LabeledCloud& cloud);
  void invalidateTrees() { trees_current_ = false; }
  void buildTrees() const;

  template <class Visit>
  bool walkFine(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const;
  template <class Visit>
  bool walkCoarse(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const;
  template <class Visit>
  bool walkTree(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const;

  AttentionRegion attention_;
  MapConfig config_;
  OccupancyModel model_;
  detail::KeyGrid fine_grid_, coarse_grid_;
  DenseBox fine_dense_;       // dual mode
  VoxelBlocks coarse_dense_;  // dual mode
  // Single modes: the map. Dual mode: trees built from the dense blocks.
  mutable std::unique_ptr<octomap::OcTree> coarse_;
  mutable std::unique_ptr<RoiOcTree> fine_;
  mutable bool trees_current_ = true;
};

template <class Visit>
bool DualMap::walkFine(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const {
  return detail::walkKeys(fine_grid_, ray, detail::WalkEnd::Interval, ta, tb,
                          [&](const octomap::OcTreeKey& key, double t_enter) {
                            const std::ptrdiff_t i = fine_dense_.index(key);
                            const std::uint8_t bits =
                                i != DenseBox::kOutside
                                    ? fine_dense_.bits(static_cast<std::size_t>(i))
                                    : attentionBits(fine_grid_.keyCenter(key));
                            return visit(RayStep{key, t_enter, bits, true});
                          });
}

template <class Visit>
bool DualMap::walkCoarse(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const {
  VoxelBlocks::Cursor cursor;
  return detail::walkKeys(coarse_grid_, ray, detail::WalkEnd::Interval, ta, tb,
                          [&](const octomap::OcTreeKey& key, double t_enter) {
                            const std::ptrdiff_t i = coarse_dense_.find(key, cursor);
                            const std::uint8_t bits =
                                i != VoxelBlocks::kAbsent
                                    ? coarse_dense_.bits(static_cast<std::size_t>(i))
                                    : attentionBits(coarse_grid_.keyCenter(key));
                            return visit(RayStep{key, t_enter, bits, false});
                          });
}

template <class Visit>
bool DualMap::walkTree(const detail::WalkRay& ray, double ta, double tb, Visit& visit) const {
  const RoiOcTree& tree = *fine_;
  return detail::walkKeys(tree, ray, detail::WalkEnd::Interval, ta, tb,
                          [&](const octomap::OcTreeKey& key, double t_enter) {
                            std::uint8_t bits = attentionBits(fine_grid_.keyCenter(key));
                            if (const RoiOcTreeNode* node = tree.search(key)) {
                              bits |=
                                  voxel_bits::kObserved |
                                  static_cast<std::uint8_t>(classifyLogOdds(node->getLogOdds()));
                              if (node->isRoi()) bits |= voxel_bits::kRoi;
                            }
                            return visit(RayStep{key, t_enter, bits, true});
                          });
}

template <class Visit>
void DualMap::walkRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double max_length, Visit&& visit) const {
  const double norm = direction.norm();
  if (!(norm > 0) || !(max_length > 0) || !origin.allFinite()) return;
  const detail::WalkRay ray = detail::makeRay(origin, direction / norm, max_length);
  if (!dual()) {
    walkTree(ray, 0.0, max_length, visit);
    return;
  }
  const auto inside = detail::lineSphereInterval(ray.originVector(), ray.directionVector(),
                                                 attention_.center, attention_.radius);
  if (!inside || inside->second <= 0 || inside->first >= max_length) {
    walkCoarse(ray, 0.0, max_length, visit);
    return;
  }
  const double t0 = std::max(0.0, inside->first);
  const double t1 = std::min(max_length, inside->second);
  if (t0 > 0 && !walkCoarse(ray, 0.0, t0, visit)) return;
  if (!walkFine(ray, t0, t1, visit)) return;
  if (t1 < max_length) walkCoarse(ray, t1, max_length, visit);
}

template <class F>
void DualMap::forEachRoiKeyInAttention(F&& f) const {
  if (dual()) {
    fine_dense_.forEachKey([&](const octomap::OcTreeKey& key, std::size_t i) {
      const std::uint8_t b = fine_dense_.bits(i);
      if ((b & voxel_bits::kRoi) != 0 && (b & voxel_bits::kInAttention) != 0) f(key);
    });
    return;
  }
  const RoiOcTree& tree = *fine_;
  if (tree.getRoot() == nullptr) return;
  const Eigen::Vector3d lo = attention_.center.array() - attention_.radius;
  const Eigen::Vector3d hi = attention_.center.array() + attention_.radius;
  const octomap::point3d min(static_cast<float>(lo.x()), static_cast<float>(lo.y()),
                             static_cast<float>(lo.z()));
  const octomap::point3d max(static_cast<float>(hi.x()), static_cast<float>(hi.y()),
                             static_cast<float>(hi.z()));
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(min, max), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!it->isRoi()) continue;
    // A pruned leaf stands for all the leaf-resolution voxels under it.
    detail::forEachKeyInCube(it.getIndexKey(), 1u << (depth - it.getDepth()),
                             [&](const octomap::OcTreeKey& k) {
                               if (attention_.contains(fine_grid_.keyCenter(k))) f(k);
                             });
  }
}

template <class F>
void DualMap::forEachCoarseVoxel(F&& f) const {
  if (!dual()) return;
  coarse_dense_.forEachKey([&](const octomap::OcTreeKey& key, std::size_t i) {
    if (coarse_dense_.observed(i)) f(key, coarse_dense_.logOdds(i));
  });
}

}  // namespace fvp
