#pragma once
// ROI frontier targets (docs/design.md#roi-frontiers): the free
// 6-neighbours of ROI voxels that have at least one unknown 6-neighbour,
// restricted to the Attention Region (the sampling tree). Voxels are leaves of
// the ROI octree; neighbour states are read from that tree.

#include <Eigen/Core>
#include <fvp/map/dual_map.hpp>
#include <vector>

namespace fvp {

/// Centres of the frontier voxels (each once), sorted lexicographically by key.
std::vector<Eigen::Vector3d> roiFrontierTargets(const DualMap& map);

/// Centres of the ROI voxels (leaf resolution) of the ROI octree inside the
/// Attention Region.
std::vector<Eigen::Vector3d> roiVoxelCenters(const DualMap& map);

}  // namespace fvp
