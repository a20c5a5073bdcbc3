#pragma once
// Map files of a DualMap in a folder (docs/design.md#map-files):
//   coarse.bt   standard OctoMap binary tree (opens in octovis); in single
//               modes the single tree's occupancy
//   coarse.ot   the coarse OcTree with full log-odds (dual mode only; lossless)
//   fine.ot     the ROI octree (fine tree, or the single tree), tree type "RoiOcTree"
//   roi.ply     ASCII PLY of the ROI voxel centres
//   map.yaml    mode, resolutions, sensor model and Attention Region
// Every file is written atomically.

#include <filesystem>
#include <fvp/map/dual_map.hpp>

namespace fvp {

void writeMapFiles(const DualMap& map, const std::filesystem::path& folder);
/// Loads what writeMapFiles wrote; fvp::Error naming the bad file otherwise.
DualMap readMapFiles(const std::filesystem::path& folder);

/// ASCII PLY (x y z float vertices) of the ROI voxel centres of the map.
void writeRoiPly(const DualMap& map, const std::filesystem::path& path);

}  // namespace fvp
