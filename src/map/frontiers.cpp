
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

/// The key arithmetic of the ROI map (the resolution inside the sphere).
detail::KeyGrid roiGrid(const DualMap& map) {
  return detail::KeyGrid(map.resolutionAt(map.attention().center));
}

Eigen::Vector3d centerOf(const detail::KeyGrid& grid, const Key& k) {
  return {grid.keyToCoord(static_cast<octomap::key_type>(k[0])),
          grid.keyToCoord(static_cast<octomap::key_type>(k[1])),
          grid.keyToCoord(static_cast<octomap::key_type>(k[2]))};
}

bool inKeyRange(const Key& k) {
  return std::all_of(k.begin(), k.end(), [](int v) { return v >= 0 && v <= 0xFFFF; });
}

VoxelState stateOf(const DualMap& map, const Key& k) {
  if (!inKeyRange(k)) return VoxelState::Unknown;
  return map.roiMapState(octomap::OcTreeKey(static_cast<octomap::key_type>(k[0]),
                                            static_cast<octomap::key_type>(k[1]),
                                            static_cast<octomap::key_type>(k[2])));
}

/// Leaf-resolution keys of the ROI voxels whose centre is inside the sphere.
std::vector<Key> roiKeys(const DualMap& map) {
  std::vector<Key> keys;
  map.forEachRoiKeyInAttention([&](const octomap::OcTreeKey& k) {
    keys.push_back(Key{k[0], k[1], k[2]});
  });
  return keys;
}

}  // namespace

std::vector<Eigen::Vector3d> roiVoxelCenters(const DualMap& map) {
  std::vector<Key> keys = roiKeys(map);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Eigen::Vector3d> centers;
  centers.reserve(keys.size());
  const detail::KeyGrid grid = roiGrid(map);
  for (const Key& k : keys) centers.push_back(centerOf(grid, k));
  return centers;
}

std::vector<Eigen::Vector3d> roiFrontierTargets(const DualMap& map) {
  const detail::KeyGrid grid = roiGrid(map);
  std::set<Key> frontier;
  for (const Key& roi : roiKeys(map)) {
    for (const auto& n : kNeighbours) {
      const Key candidate{roi[0] + n[0], roi[1] + n[1], roi[2] + n[2]};
      if (!inKeyRange(candidate) || frontier.count(candidate) > 0) continue;
      if (!map.attention().contains(centerOf(grid, candidate))) continue;
      if (stateOf(map, candidate) != VoxelState::Free) continue;
      for (const auto& m : kNeighbours) {
        const Key next{candidate[0] + m[0], candidate[1] + m[1], candidate[2] + m[2]};
        if (stateOf(map, next) == VoxelState::Unknown) {
          frontier.insert(candidate);
          break;
        }
      }
    }
  }
  std::vector<Eigen::Vector3d> centers;
  centers.reserve(frontier.size());
  for (const Key& k : frontier) centers.push_back(centerOf(grid, k));
  return centers;
}

}  // namespace fvp
