#include <octomap/AbstractOcTree.h>

#include <cstdio>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/octree_file.hpp>
#include <fvp/core/quiet_stderr.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/map/frontiers.hpp>
#include <fvp/map/map_bounds.hpp>
#include <fvp/map/map_files.hpp>
#include <sstream>

namespace fvp {
namespace {

namespace fs = std::filesystem;

/// A standard OcTree with the occupancy of `tree` (for octovis).
std::unique_ptr<octomap::OcTree> occupancyCopy(const RoiOcTree& tree) {
  auto copy = std::make_unique<octomap::OcTree>(tree.getResolution());
  copy->setClampingThresMin(tree.getClampingThresMin());
  copy->setClampingThresMax(tree.getClampingThresMax());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    copy->setNodeValue(it.getKey(), it->getLogOdds(), true);
  }
  copy->updateInnerOccupancy();
  return copy;
}

template <class Tree>
void writeFullTree(const Tree& tree, const fs::path& path) {
  writeAtomic(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out || !tree.write(out)) throw Error(path, "cannot write octree");
  });
}

void writeBinaryTree(const octomap::OcTree& tree, const fs::path& path) {
  writeAtomic(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out || !tree.writeBinaryConst(out)) throw Error(path, "cannot write octree");
  });
}

/// Reads an .ot file after checking its structure (type, resolution, every
/// node present, nothing after), so OctoMap never parses a bad stream.
template <class Tree>
std::unique_ptr<Tree> readFullTree(const fs::path& path, const std::string& type,
                                   int payload_floats) {
  const std::string bytes = readText(path);
  const OctreeFileHeader header = checkFullOctree(bytes, path, type, payload_floats);
  if (!mapResolutionRange().contains(header.resolution))
    throw Error(path, "resolution " + numberText(header.resolution) + " m is not " +
                          mapResolutionRange().describe());
  if (header.size == 0) return std::make_unique<Tree>(header.resolution);
  std::istringstream in(bytes);
  std::unique_ptr<octomap::AbstractOcTree> tree(withFile(path, [&] {
    QuietStderr quiet;  // OctoMap's "Reading octree type ..." lines
    return octomap::AbstractOcTree::read(in);
  }));
  if (!tree || tree->getTreeType() != type) throw Error(path, "not a readable OctoMap .ot file");
  return std::unique_ptr<Tree>(static_cast<Tree*>(tree.release()));
}

YAML::Node configToYaml(const DualMap& map) {
  const MapConfig& c = map.config();
  YAML::Node node;
  node["mode"] = mapModeName(c.mode);
  node["coarse_resolution"] = c.coarse_resolution;
  node["fine_resolution"] = c.fine_resolution;
  node["max_range"] = c.max_range;
  node["prob_hit"] = c.prob_hit;
  node["prob_miss"] = c.prob_miss;
  node["clamp_min"] = c.clamp_min;
  node["clamp_max"] = c.clamp_max;
  node["roi_prob_hit"] = c.roi_prob_hit;
  node["roi_prob_miss"] = c.roi_prob_miss;
  node["attention"]["center"] = vector3ToYaml(map.attention().center);
  node["attention"]["radius"] = map.attention().radius;
  return node;
}

std::pair<MapConfig, AttentionRegion> configFromYaml(const fs::path& file) {
  const YAML::Node node = loadYamlFile(file);
  MapConfig c;
  try {
    c.mode = parseMapMode(required<std::string>(node, "mode", file));
  } catch (const Error& e) {
    if (!e.path().empty()) throw;
    throw Error(file, e.problem());
  }
  c.coarse_resolution = requiredIn(node, "coarse_resolution", mapResolutionRange(), file);
  c.fine_resolution = requiredIn(node, "fine_resolution", mapResolutionRange(), file);
  c.max_range = optional<double>(node, "max_range", c.max_range, file);
  c.prob_hit = optional<double>(node, "prob_hit", c.prob_hit, file);
  c.prob_miss = optional<double>(node, "prob_miss", c.prob_miss, file);
  c.clamp_min = optional<double>(node, "clamp_min", c.clamp_min, file);
  c.clamp_max = optional<double>(node, "clamp_max", c.clamp_max, file);
  c.roi_prob_hit = optional<double>(node, "roi_prob_hit", c.roi_prob_hit, file);
  c.roi_prob_miss = optional<double>(node, "roi_prob_miss", c.roi_prob_miss, file);
  const YAML::Node attention = requireKey(node, "attention", file);
  AttentionRegion region;
  region.center = requireVector3(attention, "center", file);
  region.radius = requiredIn(attention, "radius", Range::positive(kMaxAttentionRadius), file);
  return {c, region};
}

}  // namespace

void writeRoiPly(const DualMap& map, const fs::path& path) {
  const std::vector<Eigen::Vector3d> centers = roiVoxelCenters(map);
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment fvp ROI voxel centres, world frame, metres\n"
      << "element vertex " << centers.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\nend_header\n";
  char line[96];
  for (const Eigen::Vector3d& c : centers) {
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f\n", c.x(), c.y(), c.z());
    out << line;
  }
  writeTextAtomic(path, out.str());
}

void writeMapFiles(const DualMap& map, const fs::path& folder) {
  fs::create_directories(folder);
  if (map.coarseTree() != nullptr) {
    writeBinaryTree(*map.coarseTree(), folder / "coarse.bt");
    writeFullTree(*map.coarseTree(), folder / "coarse.ot");
  } else {
    writeBinaryTree(*occupancyCopy(map.roiTree()), folder / "coarse.bt");
  }
  writeFullTree(map.roiTree(), folder / "fine.ot");
  writeRoiPly(map, folder / "roi.ply");
  writeYamlFile(folder / "map.yaml", configToYaml(map));
}

DualMap readMapFiles(const fs::path& folder) {
  const std::pair<MapConfig, AttentionRegion> read = configFromYaml(folder / "map.yaml");
  const MapConfig& config = read.first;
  DualMap map = withFile(folder / "map.yaml", [&] { return DualMap(read.second, config); });
  std::unique_ptr<octomap::OcTree> coarse;
  if (config.mode == MapMode::Dual) {
    coarse = readFullTree<octomap::OcTree>(folder / "coarse.ot", "OcTree", 1);
  }
  auto fine = readFullTree<RoiOcTree>(folder / "fine.ot", "RoiOcTree", 2);
  try {
    map.setTrees(std::move(coarse), std::move(fine));
  } catch (const Error& e) {
    throw Error(folder, e.problem());
  }
  return map;
}

}  // namespace fvp
