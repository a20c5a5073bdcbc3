// ROI frontier extraction against its definition, evaluated by brute force
// over every voxel of a hand-built fine tree.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/map/frontiers.hpp>
#include <map>
#include <memory>
#include <set>

namespace fvp {
namespace {

using Key = std::array<int, 3>;
enum class Cell { Free, Occupied, Roi, UnknownNode };

struct HandBuilt {
  DualMap map;
  std::map<Key, Cell> cells;  // every node set; absent = no node
};

HandBuilt handBuilt(MapMode mode) {
  AttentionRegion region;
  region.center = Eigen::Vector3d(-0.2021, 0.3113, 0.9507);
  region.radius = 0.0391;
  HandBuilt out{DualMap(region, MapConfig{mode}), {}};
  auto built = std::make_unique<RoiOcTree>(out.map.resolutionAt(region.center));
  RoiOcTree& tree = *built;
  Rng rng(21);
  // Three ROI blobs (one straddling the sphere's surface), a free shell
  // around them, and random free / occupied / unknown-probability voxels.
  const std::vector<std::pair<Eigen::Vector3d, double>> blobs = {
      {region.center + Eigen::Vector3d(0.01, -0.005, 0.0), 0.011},
      {region.center + Eigen::Vector3d(-0.02, 0.015, -0.01), 0.007},
      {region.center + Eigen::Vector3d(0.0, 0.0, 0.036), 0.008}};
  const double res = tree.getResolution();
  const Eigen::Vector3d lo = region.center.array() - (region.radius + 4 * res);
  const Eigen::Vector3d hi = region.center.array() + (region.radius + 4 * res);
  const octomap::OcTreeKey a = tree.coordToKey(lo.x(), lo.y(), lo.z());
  const octomap::OcTreeKey b = tree.coordToKey(hi.x(), hi.y(), hi.z());
  for (int x = a[0]; x <= b[0]; ++x) {
    for (int y = a[1]; y <= b[1]; ++y) {
      for (int z = a[2]; z <= b[2]; ++z) {
        const octomap::OcTreeKey key(x, y, z);
        const octomap::point3d c3 = tree.keyToCoord(key);
        const Eigen::Vector3d c(c3.x(), c3.y(), c3.z());
        double nearest = 1e9;
        for (const auto& [center, radius] : blobs)
          nearest = std::min(nearest, (c - center).norm() - radius);
        Cell cell;
        if (nearest <= 0) {
          cell = Cell::Roi;
        } else if (nearest <= 2.5 * res) {
          const double u = rng.uniform();
          if (u < 0.6)
            cell = Cell::Free;
          else if (u < 0.75)
            cell = Cell::UnknownNode;
          else if (u < 0.8)
            cell = Cell::Occupied;
          else
            continue;
        } else {
          const double u = rng.uniform();
          if (u < 0.3)
            cell = Cell::Free;
          else if (u < 0.35)
            cell = Cell::Occupied;
          else
            continue;
        }
        float occupancy = std::log(0.2f / 0.8f);
        float roi = 0;
        if (cell == Cell::Occupied || cell == Cell::Roi) occupancy = std::log(0.9f / 0.1f);
        if (cell == Cell::UnknownNode) occupancy = 0.1f;
        if (cell == Cell::Roi) roi = std::log(0.9f / 0.1f);
        if (cell == Cell::Occupied) roi = std::log(0.3f / 0.7f);
        tree.setNodeValue(key, occupancy, true)->setRoiLogOdds(roi);
        out.cells[{x, y, z}] = cell;
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  out.map.setTrees(mode == MapMode::Dual ? std::make_unique<octomap::OcTree>(0.01) : nullptr,
                   std::move(built));
  return out;
}

std::set<Key> bruteForceFrontiers(const HandBuilt& hand) {
  const RoiOcTree& tree = hand.map.roiTree();
  const AttentionRegion& region = hand.map.attention();
  const auto center = [&](const Key& k) {
    const octomap::point3d c = tree.keyToCoord(octomap::OcTreeKey(k[0], k[1], k[2]));
    return Eigen::Vector3d(c.x(), c.y(), c.z());
  };
  const auto cellOf = [&](const Key& k) {
    const auto it = hand.cells.find(k);
    return it == hand.cells.end() ? Cell::UnknownNode : it->second;  // no node = unknown
  };
  const int six[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::set<Key> frontier;
  for (const auto& [k, cell] : hand.cells) {
    if (cell != Cell::Free || !region.contains(center(k))) continue;
    bool near_roi = false, near_unknown = false;
    for (const auto& d : six) {
      const Key n{k[0] + d[0], k[1] + d[1], k[2] + d[2]};
      near_roi |= cellOf(n) == Cell::Roi && region.contains(center(n));
      near_unknown |= cellOf(n) == Cell::UnknownNode;
    }
    if (near_roi && near_unknown) frontier.insert(k);
  }
  return frontier;
}

class FrontiersAgainstDefinition : public ::testing::TestWithParam<MapMode> {};

TEST_P(FrontiersAgainstDefinition, SameVoxels) {
  const HandBuilt hand = handBuilt(GetParam());
  const RoiOcTree& tree = hand.map.roiTree();
  bool pruned_roi = false;  // the blobs' interiors were pruned into bigger leaves
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    pruned_roi |= it->isRoi() && it.getDepth() < tree.getTreeDepth();
  }
  if (GetParam() == MapMode::Dual) {
    EXPECT_TRUE(pruned_roi);
  }

  const std::set<Key> expected = bruteForceFrontiers(hand);
  std::set<Key> found;
  for (const Eigen::Vector3d& c : roiFrontierTargets(hand.map)) {
    const octomap::OcTreeKey k = tree.coordToKey(c.x(), c.y(), c.z());
    EXPECT_TRUE(found.insert({k[0], k[1], k[2]}).second) << "duplicate " << c.transpose();
  }
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected.size(), GetParam() == MapMode::Dual ? 50u : 5u);

  std::size_t roi_inside = 0;
  for (const auto& [k, cell] : hand.cells) {
    const octomap::point3d c = tree.keyToCoord(octomap::OcTreeKey(k[0], k[1], k[2]));
    roi_inside += cell == Cell::Roi && hand.map.attention().contains({c.x(), c.y(), c.z()});
  }
  EXPECT_EQ(roiVoxelCenters(hand.map).size(), roi_inside);
}

INSTANTIATE_TEST_SUITE_P(Modes, FrontiersAgainstDefinition,
                         ::testing::Values(MapMode::Dual, MapMode::SingleCoarse),
                         [](const auto& info) { return std::string(mapModeName(info.param)); });

TEST(Frontiers, EmptyMapHasNone) {
  AttentionRegion region;
  region.center = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_TRUE(roiFrontierTargets(DualMap(region)).empty());
}

}  // namespace
}  // namespace fvp
