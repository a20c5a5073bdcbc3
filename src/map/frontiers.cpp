
#include <algorithm>
#include <array>
#include <fvp/map/frontiers.hpp>
#include <set>
#include <tuple>

namespace fvp {
namespace {

using Key = std::array<int, 3>;

constexpr int kNeighbours[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

Eigen::Vector3d centerOf(const RoiOcTree& tree, const Key& k) {
  return {tree.keyToCoord(static_cast<octomap::key_type>(k[0])),
          tree.keyToCoord(static_cast<octomap::key_type>(k[1])),
          tree.keyToCoord(static_cast<octomap::key_type>(k[2]))};
}

bool inKeyRange(const Key& k) {
  return std::all_of(k.begin(), k.end(), [](int v) { return v >= 0 && v <= 0xFFFF; });
}

VoxelState stateOf(const RoiOcTree& tree, const Key& k) {
  if (!inKeyRange(k)) return VoxelState::Unknown;
  const RoiOcTreeNode* node = tree.search(octomap::OcTreeKey(static_cast<octomap::key_type>(k[0]),
                                                             static_cast<octomap::key_type>(k[1]),
                                                             static_cast<octomap::key_type>(k[2])));
  return node == nullptr ? VoxelState::Unknown : classifyLogOdds(node->getLogOdds());
}

/// Leaf-resolution keys of the ROI voxels whose centre is inside the sphere
/// (a pruned ROI leaf stands for all the finest voxels under it).
std::vector<Key> roiKeys(const DualMap& map) {
  const RoiOcTree& tree = map.roiTree();
  const AttentionRegion& region = map.attention();
  std::vector<Key> keys;
  if (tree.getRoot() == nullptr) return keys;
  const Eigen::Vector3d lo = region.center.array() - region.radius;
  const Eigen::Vector3d hi = region.center.array() + region.radius;
  const octomap::point3d min(static_cast<float>(lo.x()), static_cast<float>(lo.y()),
                             static_cast<float>(lo.z()));
  const octomap::point3d max(static_cast<float>(hi.x()), static_cast<float>(hi.y()),
                             static_cast<float>(hi.z()));
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(min, max), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!it->isRoi()) continue;
    const octomap::OcTreeKey base = it.getIndexKey();
    const int span = 1 << (depth - it.getDepth());
    for (int dx = 0; dx < span; ++dx) {
      for (int dy = 0; dy < span; ++dy) {
        for (int dz = 0; dz < span; ++dz) {
          const Key k{base[0] + dx, base[1] + dy, base[2] + dz};
          if (region.contains(centerOf(tree, k))) keys.push_back(k);
        }
      }
    }
  }
  return keys;
}

}  // namespace

std::vector<Eigen::Vector3d> roiVoxelCenters(const DualMap& map) {
  std::vector<Key> keys = roiKeys(map);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Eigen::Vector3d> centers;
  centers.reserve(keys.size());
  for (const Key& k : keys) centers.push_back(centerOf(map.roiTree(), k));
  return centers;
}

std::vector<Eigen::Vector3d> roiFrontierTargets(const DualMap& map) {
  const RoiOcTree& tree = map.roiTree();
  std::set<Key> frontier;
  for (const Key& roi : roiKeys(map)) {
    for (const auto& n : kNeighbours) {
      const Key candidate{roi[0] + n[0], roi[1] + n[1], roi[2] + n[2]};
      if (!inKeyRange(candidate) || frontier.count(candidate) > 0) continue;
      if (!map.attention().contains(centerOf(tree, candidate))) continue;
      if (stateOf(tree, candidate) != VoxelState::Free) continue;
      for (const auto& m : kNeighbours) {
        const Key next{candidate[0] + m[0], candidate[1] + m[1], candidate[2] + m[2]};
        if (stateOf(tree, next) == VoxelState::Unknown) {
          frontier.insert(candidate);
          break;
        }
      }
    }
  }
  std::vector<Eigen::Vector3d> centers;
  centers.reserve(frontier.size());
  for (const Key& k : frontier) centers.push_back(centerOf(tree, k));
  return centers;
}

}  // namespace fvp
