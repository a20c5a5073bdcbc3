// Unknown volume inside the Attention Region, and map files.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/map/frontiers.hpp>
#include <fvp/map/map_files.hpp>
#include <memory>
#include <string>

#include "test_scenes.hpp"

namespace fvp {
namespace {

namespace fs = std::filesystem;

AttentionRegion region() {
  AttentionRegion r;
  r.center = Eigen::Vector3d(0.2017, -0.1103, 0.9521);
  r.radius = 0.05;
  return r;
}

/// Voxel centres of a grid of `res` (OctoMap's) inside the sphere, counted by hand.
std::size_t centresInside(const AttentionRegion& r, double res) {
  std::size_t n = 0;
  const int lo[3] = {static_cast<int>(std::floor((r.center.x() - r.radius) / res)) - 1,
                     static_cast<int>(std::floor((r.center.y() - r.radius) / res)) - 1,
                     static_cast<int>(std::floor((r.center.z() - r.radius) / res)) - 1};
  const int span = static_cast<int>(2 * r.radius / res) + 3;
  for (int x = lo[0]; x < lo[0] + span; ++x)
    for (int y = lo[1]; y < lo[1] + span; ++y)
      for (int z = lo[2]; z < lo[2] + span; ++z)
        n += r.contains(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * res);
  return n;
}

TEST(UnknownVolume, EmptyMapIsTheWholeSphere) {
  for (MapMode mode : {MapMode::Dual, MapMode::SingleFine, MapMode::SingleCoarse}) {
    const DualMap map(region(), MapConfig{mode});
    const double res = mode == MapMode::SingleCoarse ? 0.01 : 0.003;
    const double volume = map.unknownVolumeInAttention();
    EXPECT_NEAR(volume, centresInside(region(), res) * res * res * res, 1e-12);
    EXPECT_NEAR(volume, 4.0 / 3.0 * M_PI * std::pow(0.05, 3),
                mode == MapMode::SingleCoarse ? 0.1 * volume : 0.01 * volume);
  }
}

TEST(UnknownVolume, ShrinksByTheKnownVoxels) {
  DualMap map(region());
  auto tree = std::make_unique<RoiOcTree>(0.003);
  const double before = map.unknownVolumeInAttention();
  // 5 voxels inside: free, occupied, free, unknown-probability (observed all
  // the same), occupied.
  const float values[5] = {-1.0f, 2.0f, -0.5f, 0.1f, 0.9f};
  for (int i = 0; i < 5; ++i) {
    tree->setNodeValue(
        tree->coordToKey(region().center.x() + 0.003 * i, region().center.y(), region().center.z()),
        values[i]);
  }
  // One outside the sphere does not count.
  tree->setNodeValue(tree->coordToKey(region().center.x() + 0.2, 0, 0), -1.0f);
  map.setTrees(std::make_unique<octomap::OcTree>(0.01), std::move(tree));
  EXPECT_NEAR(map.unknownVolumeInAttention(), before - 5 * std::pow(0.003, 3), 1e-15);
}

TEST(UnknownVolume, ConflictingEvidenceDoesNotMakeAVoxelUnknownAgain) {
  // A leaf swaying in the wind: hit once, then seen through twice. Its
  // occupancy returns to the 0.4-0.6 band, yet it has been observed.
  DualMap map(region());
  const Eigen::Vector3d origin = region().center + Eigen::Vector3d(0, 0, 0.3);
  const Eigen::Vector3d leaf = region().center,
                        behind = region().center - Eigen::Vector3d(0, 0, 0.03);
  const auto scan = [&](const Eigen::Vector3d& point) {
    LabeledCloud cloud;
    cloud.origin = origin;
    cloud.points = {point};
    cloud.roi = {0};
    map.insert(cloud);
    return map.unknownVolumeInAttention();
  };
  double previous = map.unknownVolumeInAttention();
  for (const Eigen::Vector3d& point : {leaf, behind, behind}) {
    const double now = scan(point);
    EXPECT_LE(now, previous);
    previous = now;
  }
  EXPECT_EQ(map.state(leaf), VoxelState::Unknown);  // hit + 2 misses: p = 0.51
  EXPECT_LT(previous, 4.0 / 3.0 * M_PI * std::pow(0.05, 3));
}

TEST(MapFiles, WriteThenReadKeepsEveryVoxel) {
  DualMap map(region());
  Rng rng(3);
  const AttentionRegion r = region();
  map.insert(test::randomScan(r, r.center + Eigen::Vector3d(0.25, 0.05, 0.1), 600, rng));
  map.insert(test::randomScan(r, r.center + Eigen::Vector3d(-0.1, 0.22, 0.0), 600, rng));
  const fs::path folder = fs::temp_directory_path() / "fvp_map_files_test";
  fs::remove_all(folder);
  writeMapFiles(map, folder);
  for (const char* name : {"coarse.bt", "coarse.ot", "fine.ot", "roi.ply", "map.yaml"}) {
    EXPECT_TRUE(fs::exists(folder / name)) << name;
  }
  const DualMap loaded = readMapFiles(folder);
  EXPECT_EQ(loaded.mode(), MapMode::Dual);
  EXPECT_EQ(loaded.attention().center, r.center);
  EXPECT_EQ(loaded.attention().radius, r.radius);
  std::size_t leaves = 0;
  for (auto it = map.roiTree().begin_leafs(); it != map.roiTree().end_leafs(); ++it, ++leaves) {
    const RoiOcTreeNode* node = loaded.roiTree().search(it.getKey(), it.getDepth());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(node->getLogOdds(), it->getLogOdds());
    EXPECT_EQ(node->getRoiLogOdds(), it->getRoiLogOdds());
  }
  EXPECT_GT(leaves, 100u);
  for (auto it = map.coarseTree()->begin_leafs(); it != map.coarseTree()->end_leafs(); ++it) {
    const octomap::OcTreeNode* node = loaded.coarseTree()->search(it.getKey(), it.getDepth());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(node->getLogOdds(), it->getLogOdds());
  }
  // coarse.bt is a standard binary OcTree: occupied where the map's coarse tree is.
  octomap::OcTree binary(0.1);
  ASSERT_TRUE(binary.readBinary((folder / "coarse.bt").string()));
  EXPECT_DOUBLE_EQ(binary.getResolution(), 0.01);
  for (auto it = map.coarseTree()->begin_leafs(); it != map.coarseTree()->end_leafs(); ++it) {
    const octomap::OcTreeNode* node = binary.search(it.getKey(), it.getDepth());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(binary.isNodeOccupied(node), map.coarseTree()->isNodeOccupied(*it));
  }
  // roi.ply lists the ROI voxel centres.
  std::ifstream ply(folder / "roi.ply");
  std::string line;
  std::size_t vertices = 0, rows = 0;
  bool header = true;
  while (std::getline(ply, line)) {
    if (header) {
      if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
      if (line == "end_header") header = false;
      continue;
    }
    const Eigen::Vector3d p = [&] {
      std::istringstream in(line);
      Eigen::Vector3d v;
      in >> v.x() >> v.y() >> v.z();
      return v;
    }();
    EXPECT_TRUE(map.isRoi(p)) << p.transpose();
    ++rows;
  }
  EXPECT_EQ(rows, vertices);
  EXPECT_GT(vertices, 10u);
  fs::remove_all(folder);
}

TEST(MapFiles, SingleModeRoundTripAndBadFolders) {
  DualMap map(region(), MapConfig{MapMode::SingleCoarse});
  Rng rng(4);
  const AttentionRegion r = region();
  map.insert(test::randomScan(r, r.center + Eigen::Vector3d(0.25, 0.05, 0.1), 300, rng));
  const fs::path folder = fs::temp_directory_path() / "fvp_map_files_single";
  fs::remove_all(folder);
  writeMapFiles(map, folder);
  EXPECT_FALSE(fs::exists(folder / "coarse.ot"));
  const DualMap loaded = readMapFiles(folder);
  EXPECT_EQ(loaded.mode(), MapMode::SingleCoarse);
  EXPECT_EQ(loaded.coarseTree(), nullptr);
  EXPECT_EQ(loaded.roiTree().getNumLeafNodes(), map.roiTree().getNumLeafNodes());
  // A wrong tree type in fine.ot names the file.
  fs::copy_file(folder / "coarse.bt", folder / "fine.ot", fs::copy_options::overwrite_existing);
  try {
    readMapFiles(folder);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), folder / "fine.ot");
  }
  EXPECT_THROW(readMapFiles(folder / "missing"), Error);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace fvp
