#pragma once
// The workspace tree: the camera positions the robot reaches, as an octree of
// voxels, built from random self-collision-free joint configurations (the
// paper samples ten million). Stored in the robot's base (slider base) frame,
// so one tree serves every base pose; queries take world points through the
// tree's base pose. A viewpoint outside the tree is discarded by the planner.

#include <octomap/OcTree.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/robot/robot_model.hpp>
#include <memory>

namespace fvp {

/// Limits of a workspace tree (docs/input-limits.md): voxel edges, metres, and
/// samples (10^9 take hours on one core; more never finish in a study).
inline Range workspaceResolutionRange() { return Range::closed(1e-3, 1.0); }
constexpr long kMaxWorkspaceSamples = 1'000'000'000;

struct WorkspaceOptions {
  std::uint64_t samples = 10'000'000;
  double resolution = 0.02;  // voxel edge, metres
  std::uint64_t seed = 0;
  unsigned threads = 0;  // 0 = std::thread::hardware_concurrency()
  /// Called now and then from the calling thread with samples done so far.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void WorkspaceOptions::validate() const {
  requireOption("WorkspaceOptions", "samples", static_cast<double>(samples),
                Range::closed(1, static_cast<double>(kMaxWorkspaceSamples)));
  requireOption("WorkspaceOptions", "resolution", resolution, Range::closed(0.001, 1));
  requireOption("WorkspaceOptions", "threads", threads, Range::closed(0, 1024));
}

struct WorkspaceStats {
  std::uint64_t samples = 0;
  std::uint64_t collision_free = 0;
  std::size_t voxels = 0;
  double seconds = 0.0;
};

class WorkspaceTree {
 public:
  /// Samples per chunk of the build: chunk k draws its samples from
  /// Rng(seed).fork(k), whichever thread runs it.
  static constexpr std::uint64_t kChunkSamples = 16384;

  /// An empty tree.
  explicit WorkspaceTree(double resolution = 0.02);
  /// Copies are deep (the octree is copied), moves are cheap.
  WorkspaceTree(const WorkspaceTree& other);
  WorkspaceTree& operator=(const WorkspaceTree& other);
  WorkspaceTree(WorkspaceTree&&) noexcept = default;
  WorkspaceTree& operator=(WorkspaceTree&&) noexcept = default;

  /// Samples options.samples configurations uniformly within the joint limits
  /// (sample i of chunk k drawn from Rng(seed).fork(k), so the result does not
  /// depend on the thread count), keeps the self-collision-free ones, and marks
  /// the voxel of each camera position.
  static WorkspaceTree build(const RobotModel& model, const WorkspaceOptions& options,
                             WorkspaceStats* stats = nullptr);
  /// Reads a .bt file (occupied voxels = workspace). Throws fvp::Error.
  static WorkspaceTree load(const std::filesystem::path& path);
  /// Writes a .bt file atomically. Throws fvp::Error.
  void save(const std::filesystem::path& path) const;

  /// world <- robot base, as RobotModel::setBasePose. Identity by default.
  void setBasePose(const Pose& world_from_base) { base_pose_ = world_from_base; }
  const Pose& basePose() const { return base_pose_; }

  /// Is this viewpoint position (world frame) in the workspace?
  bool contains(const Eigen::Vector3d& world_point) const;
  /// The same for a point in the robot base frame.
  bool containsInBase(const Eigen::Vector3d& base_point) const;
  /// Marks the voxel of a base-frame point as reachable.
  void insert(const Eigen::Vector3d& base_point);

  double resolution() const;
  /// Reachable voxels at full resolution.
  std::size_t voxelCount() const;
  const octomap::OcTree& octree() const { return *tree_; }

 private:
  std::shared_ptr<octomap::OcTree> tree_;
  Pose base_pose_ = Pose::Identity();
};

}  // namespace fvp
