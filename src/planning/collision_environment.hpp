#pragma once
// The obstacle octree the motion planner sees: the planner's coarse OcTree in
// dual mode (shared, not copied), else an OcTree built from the single ROI
// octree's occupied leaves at its resolution. Private to the planning module.

#include <octomap/OcTree.h>

#include <fvp/map/dual_map.hpp>
#include <memory>

namespace fvp {

/// The obstacles of `map` as an OcTree; in dual mode it aliases the map's
/// coarse tree, so the map must outlive it.
std::shared_ptr<const octomap::OcTree> collisionOctree(const DualMap& map);

}  // namespace fvp
