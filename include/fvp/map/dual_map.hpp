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

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <functional>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/labeled_cloud.hpp>
#include <fvp/map/roi_octree.hpp>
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

  /// Unknown volume (m^3) inside the Attention Region: voxels of the ROI
  /// octree whose centre is inside the sphere and that were never observed
  /// (no node), the "unobserved voxels" of the paper's IG. A node whose
  /// conflicting evidence (a leaf swaying in the wind: hit, miss, miss) puts it
  /// back in the 0.4-0.6 band is still observed, so this volume never grows.
  double unknownVolumeInAttention() const;

  /// The coarse tree (dual mode), or nullptr in single modes.
  const octomap::OcTree* coarseTree() const { return coarse_.get(); }
  octomap::OcTree* coarseTree() { return coarse_.get(); }
  /// The ROI octree: the fine tree (dual mode) or the single tree.
  const RoiOcTree& roiTree() const { return *fine_; }
  RoiOcTree& roiTree() { return *fine_; }

  /// Replaces the trees (map files loading). The trees must match the mode
  /// and resolutions of the config; fvp::Error otherwise.
  void setTrees(std::unique_ptr<octomap::OcTree> coarse, std::unique_ptr<RoiOcTree> fine);

 private:
  bool fineAnswers(const Eigen::Vector3d& point) const;

  AttentionRegion attention_;
  MapConfig config_;
  std::unique_ptr<octomap::OcTree> coarse_;
  std::unique_ptr<RoiOcTree> fine_;
};

}  // namespace fvp
