#include "collision_environment.hpp"

#include <fvp/map/roi_octree.hpp>

namespace fvp {

std::shared_ptr<const octomap::OcTree> collisionOctree(const DualMap& map) {
  if (map.mode() == MapMode::Dual) {
    // The coarse voxels OctoMap calls occupied (p >= 0.5), as for the single
    // tree below: free and unknown space are no obstacle, and building the
    // whole coarse tree after every scan would cost far more.
    auto tree = std::make_shared<octomap::OcTree>(map.config().coarse_resolution);
    map.forEachCoarseVoxel([&](const octomap::OcTreeKey& key, float log_odds) {
      if (log_odds >= tree->getOccupancyThresLog()) tree->setNodeValue(key, log_odds, true);
    });
    tree->updateInnerOccupancy();
    return tree;
  }
  const RoiOcTree& roi = map.roiTree();
  auto tree = std::make_shared<octomap::OcTree>(roi.getResolution());
  for (auto it = roi.begin_leafs(), end = roi.end_leafs(); it != end; ++it) {
    if (!roi.isNodeOccupied(*it)) continue;
    // A pruned leaf stands for a cube of voxels: set them all (rare: the
    // occupied surface seldom prunes).
    const unsigned depth = it.getDepth();
    const unsigned max_depth = roi.getTreeDepth();
    if (depth == max_depth) {
      tree->setNodeValue(it.getKey(), it->getLogOdds(), true);
      continue;
    }
    const double size = it.getSize(), res = roi.getResolution();
    const octomap::point3d c = it.getCoordinate();
    const int n = static_cast<int>(size / res + 0.5);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          tree->setNodeValue(
              octomap::point3d(static_cast<float>(c.x() - size / 2 + (i + 0.5) * res),
                               static_cast<float>(c.y() - size / 2 + (j + 0.5) * res),
                               static_cast<float>(c.z() - size / 2 + (k + 0.5) * res)),
              it->getLogOdds(), true);
  }
  tree->updateInnerOccupancy();
  return tree;
}

}  // namespace fvp
