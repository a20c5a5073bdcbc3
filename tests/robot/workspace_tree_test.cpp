#include <gtest/gtest.h>

#include <filesystem>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/workspace_tree.hpp>

#include "test_support.hpp"

namespace fvp {
namespace {

WorkspaceOptions small(unsigned threads) {
  WorkspaceOptions options;
  options.samples = 60000;
  options.resolution = 0.05;
  options.seed = 9;
  options.threads = threads;
  return options;
}

TEST(WorkspaceTree, SameSeedSameTreeForAnyThreadCount) {
  WorkspaceStats one_stats, three_stats;
  const WorkspaceTree one = WorkspaceTree::build(test::robot(), small(1), &one_stats);
  const WorkspaceTree three = WorkspaceTree::build(test::robot(), small(3), &three_stats);
  EXPECT_EQ(one_stats.collision_free, three_stats.collision_free);
  EXPECT_EQ(one.voxelCount(), three.voxelCount());
  EXPECT_GT(one.voxelCount(), 1000u);
  std::size_t differing = 0;
  for (auto it = one.octree().begin_leafs(); it != one.octree().end_leafs(); ++it)
    differing += !three.containsInBase(Eigen::Vector3d(it.getX(), it.getY(), it.getZ()));
  EXPECT_EQ(differing, 0u);
}

TEST(WorkspaceTree, HoldsExactlyTheCameraPositionsOfFreeSamples) {
  // Rebuild the same sample sequence by hand (chunk k from fork(k)).
  WorkspaceOptions options = small(2);
  options.samples = 20000;
  WorkspaceStats stats;
  const WorkspaceTree tree = WorkspaceTree::build(test::robot(), options, &stats);
  CollisionChecker checker(test::robot());
  checker.setGroundPlane(std::nullopt);
  WorkspaceTree expected(options.resolution);
  std::uint64_t free = 0;
  const Rng root(options.seed);
  for (std::uint64_t chunk = 0; chunk * WorkspaceTree::kChunkSamples < options.samples; ++chunk) {
    Rng rng = root.fork(chunk);
    for (std::uint64_t i = chunk * WorkspaceTree::kChunkSamples;
         i < std::min<std::uint64_t>(options.samples, (chunk + 1) * WorkspaceTree::kChunkSamples);
         ++i) {
      const JointVector q = test::robot().randomConfiguration(rng);
      if (checker.selfCollision(q)) continue;
      ++free;
      expected.insert(test::cameraInBase(q).block<3, 1>(0, 3));  // independent FK
    }
  }
  EXPECT_EQ(stats.collision_free, free);
  EXPECT_EQ(tree.voxelCount(), expected.voxelCount());
  for (auto it = expected.octree().begin_leafs(); it != expected.octree().end_leafs(); ++it)
    ASSERT_TRUE(tree.containsInBase(Eigen::Vector3d(it.getX(), it.getY(), it.getZ())));
}

TEST(WorkspaceTree, MembershipFollowsReachAndBasePose) {
  WorkspaceTree tree = WorkspaceTree::build(test::robot(), small(2));
  Pose base = Pose::Identity();
  base.translate(Eigen::Vector3d(5.0, -1.0, 0.3));
  base.rotate(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
  WorkspaceTree placed = tree;
  placed.setBasePose(base);
  // Fresh free samples (another seed) mostly land in voxels the build
  // marked; points beyond the arm's reach never do.
  CollisionChecker checker(test::robot());
  checker.setGroundPlane(std::nullopt);
  Rng rng(77);
  int tried = 0, in = 0, placed_in = 0;
  while (tried < 400) {
    const JointVector q = test::robot().randomConfiguration(rng);
    if (checker.selfCollision(q)) continue;
    ++tried;
    const Eigen::Vector3d p = test::cameraInBase(q).block<3, 1>(0, 3);
    in += tree.containsInBase(p);
    placed_in += placed.contains(base * p);
  }
  EXPECT_GT(in, 180);  // 60k samples at 5 cm cover about 60 % of the free positions
  EXPECT_EQ(placed_in, in);
  for (const Eigen::Vector3d& far : {Eigen::Vector3d(0.0, 1.6, 0.5), Eigen::Vector3d(0.0, 0.0, 1.5),
                                     Eigen::Vector3d(2.0, 0.0, 0.2)}) {
    EXPECT_FALSE(tree.containsInBase(far));
    EXPECT_FALSE(placed.contains(base * far));
  }
}

TEST(WorkspaceTree, SavesAndLoadsBinaryTrees) {
  const WorkspaceTree tree = WorkspaceTree::build(test::robot(), small(2));
  const auto path = std::filesystem::temp_directory_path() / "fvp_robot_test_workspace.bt";
  tree.save(path);
  const WorkspaceTree loaded = WorkspaceTree::load(path);
  EXPECT_DOUBLE_EQ(loaded.resolution(), 0.05);
  EXPECT_EQ(loaded.voxelCount(), tree.voxelCount());
  for (auto it = tree.octree().begin_leafs(); it != tree.octree().end_leafs(); ++it)
    ASSERT_TRUE(loaded.containsInBase(Eigen::Vector3d(it.getX(), it.getY(), it.getZ())));
  std::filesystem::remove(path);
  EXPECT_THROW(WorkspaceTree::load(path), Error);
}

TEST(WorkspaceTree, CommittedTreeMatchesTheUrdf) {
  // data/robots/workspace.bt: fvp-workspace --samples 10000000 --resolution 0.02 --seed 0.
  // If the URDF changes, this catches a stale tree.
  const WorkspaceTree tree =
      WorkspaceTree::load(std::string(FVP_SOURCE_DIR) + "/data/robots/workspace.bt");
  EXPECT_DOUBLE_EQ(tree.resolution(), 0.02);
  CollisionChecker checker(test::robot());
  checker.setGroundPlane(std::nullopt);
  Rng rng(31);
  int tried = 0, in = 0;
  while (tried < 2000) {
    const JointVector q = test::robot().randomConfiguration(rng);
    if (checker.selfCollision(q)) continue;
    ++tried;
    in += tree.containsInBase(test::cameraInBase(q).block<3, 1>(0, 3));
  }
  EXPECT_GT(in, 1860);  // about 97 % of fresh free positions are covered
  EXPECT_FALSE(tree.containsInBase(Eigen::Vector3d(0.0, 1.6, 0.5)));
}

}  // namespace
}  // namespace fvp
