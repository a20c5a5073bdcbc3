// The ROI octree node and tree: ROI sensor model, inner nodes, pruning and the
// .ot round trip through OctoMap's tree factory.

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fvp/map/roi_octree.hpp>
#include <memory>
#include <sstream>

namespace fvp {
namespace {

const float kHit = std::log(0.7f / 0.3f);
const float kMiss = std::log(0.4f / 0.6f);

TEST(RoiOcTree, EndpointUpdatesOccupancyAndRoi) {
  RoiOcTree tree(0.003);
  const octomap::OcTreeKey key = tree.coordToKey(0.1, 0.2, 0.3);
  tree.integrateEndpoint(key, true);
  EXPECT_NEAR(tree.search(key)->getLogOdds(), kHit, 1e-6);
  EXPECT_NEAR(tree.search(key)->getRoiLogOdds(), kHit, 1e-6);
  EXPECT_TRUE(tree.isRoi(key));
  tree.integrateEndpoint(key, false);
  tree.integrateEndpoint(key, false);
  EXPECT_NEAR(tree.search(key)->getLogOdds(), 3 * kHit, 1e-5);
  EXPECT_NEAR(tree.search(key)->getRoiLogOdds(), kHit + 2 * kMiss, 1e-5);
  EXPECT_TRUE(tree.isRoi(key));  // 0.847 - 2 * 0.405 > 0
  tree.integrateEndpoint(key, false);
  EXPECT_FALSE(tree.isRoi(key));
  EXPECT_NEAR(tree.search(key)->getLogOdds(), 4 * kHit, 1e-5);
  for (int i = 0; i < 30; ++i) tree.integrateEndpoint(key, false);
  EXPECT_NEAR(tree.search(key)->getLogOdds(), std::log(0.971 / 0.029), 1e-5);       // clamp_max
  EXPECT_NEAR(tree.search(key)->getRoiLogOdds(), std::log(0.1192 / 0.8808), 1e-5);  // clamp_min
  EXPECT_FALSE(tree.isRoi(tree.coordToKey(0.5, 0.5, 0.5)));                         // no node
}

TEST(RoiOcTree, InnerNodesHoldTheMaximumRoiOfTheirChildren) {
  RoiOcTree tree(0.01);
  const octomap::OcTreeKey a = tree.coordToKey(0.005, 0.005, 0.005);
  const octomap::OcTreeKey b = tree.coordToKey(0.015, 0.005, 0.005);  // a sibling of a
  tree.integrateEndpoint(a, false);
  tree.integrateEndpoint(b, true);
  const RoiOcTreeNode* parent = tree.search(a, tree.getTreeDepth() - 1);
  ASSERT_NE(parent, nullptr);
  EXPECT_NEAR(parent->getRoiLogOdds(), kHit, 1e-6);
  EXPECT_NEAR(tree.getRoot()->getRoiLogOdds(), kHit, 1e-6);
}

TEST(RoiOcTree, PrunesOnlyWhenRoiAgrees) {
  RoiOcTree tree(0.01);
  const auto setBlock = [&](float roi_of_last) {
    for (int i = 0; i < 8; ++i) {
      const octomap::OcTreeKey key = tree.coordToKey(
          0.005 + 0.01 * (i & 1), 0.005 + 0.01 * ((i >> 1) & 1), 0.005 + 0.01 * ((i >> 2) & 1));
      tree.setNodeValue(key, 2.0f, true)->setRoiLogOdds(i == 7 ? roi_of_last : 1.0f);
    }
    tree.updateInnerOccupancy();
    tree.prune();
  };
  setBlock(0.5f);
  const std::size_t unpruned = tree.getNumLeafNodes();
  EXPECT_EQ(unpruned, 8u);
  setBlock(1.0f);
  EXPECT_EQ(tree.getNumLeafNodes(), 1u);
  const octomap::OcTreeKey any = tree.coordToKey(0.015, 0.015, 0.005);
  EXPECT_FLOAT_EQ(tree.search(any)->getRoiLogOdds(), 1.0f);
  // Updating one voxel of the pruned block brings the block's children back.
  tree.integrateEndpoint(any, false);
  EXPECT_EQ(tree.getNumLeafNodes(), 8u);
  EXPECT_FLOAT_EQ(tree.search(tree.coordToKey(0.005, 0.005, 0.005))->getRoiLogOdds(), 1.0f);
  EXPECT_NEAR(tree.search(any)->getRoiLogOdds(), 1.0f + kMiss, 1e-6);
}

TEST(RoiOcTree, RoundTripsThroughTheOctoMapFactory) {
  RoiOcTree tree(0.003);
  struct Voxel {
    double x, y, z;
    float occupancy, roi;
  };
  const Voxel voxels[] = {
      {0.1, 0.2, 0.3, 1.5f, 0.8f}, {-0.4, 0.01, 0.7, -0.9f, -0.3f}, {0.25, -0.3, 1.1, 0.2f, 1.9f}};
  for (const Voxel& v : voxels) {
    tree.setNodeValue(tree.coordToKey(v.x, v.y, v.z), v.occupancy, true)->setRoiLogOdds(v.roi);
  }
  tree.updateInnerOccupancy();
  std::stringstream stream;
  ASSERT_TRUE(tree.write(stream));
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(stream));
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read->getTreeType(), "RoiOcTree");
  const auto* loaded = dynamic_cast<const RoiOcTree*>(read.get());
  ASSERT_NE(loaded, nullptr);
  EXPECT_DOUBLE_EQ(loaded->getResolution(), 0.003);
  EXPECT_EQ(loaded->getNumLeafNodes(), 3u);
  for (const Voxel& v : voxels) {
    const RoiOcTreeNode* node = loaded->search(loaded->coordToKey(v.x, v.y, v.z));
    ASSERT_NE(node, nullptr);
    EXPECT_FLOAT_EQ(node->getLogOdds(), v.occupancy);
    EXPECT_FLOAT_EQ(node->getRoiLogOdds(), v.roi);
  }
  // And from a file, as octovis and other OctoMap tools open it.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "fvp_roi_octree_test.ot";
  ASSERT_TRUE(tree.write(file.string()));
  std::unique_ptr<octomap::AbstractOcTree> from_file(octomap::AbstractOcTree::read(file.string()));
  std::filesystem::remove(file);
  ASSERT_NE(dynamic_cast<RoiOcTree*>(from_file.get()), nullptr);
}

}  // namespace
}  // namespace fvp
