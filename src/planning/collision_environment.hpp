#pragma once
// The obstacle octree the motion planner sees: an OcTree of the occupied
// voxels of the coarse map (dual mode) or of the single ROI octree, at its
// resolution. Private to the planning module.

#include <octomap/OcTree.h>

#include <fvp/map/dual_map.hpp>
#include <memory>

namespace fvp {

/// The obstacles of `map` as an OcTree of its own.
std::shared_ptr<const octomap::OcTree> collisionOctree(const DualMap& map);

}  // namespace fvp
