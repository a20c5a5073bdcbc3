// fvp-map: integrate every frame of a capture folder (disparity + masks +
// pose) into the dual map and write its map files.
#include <filesystem>
#include <fvp/core/error.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/frontiers.hpp>
#include <fvp/map/map_bounds.hpp>
#include <fvp/map/map_files.hpp>
#include <fvp/perception/point_cloud.hpp>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;

struct Settings {
  fvp::MapConfig map;
  fvp::CloudOptions cloud;
  std::string attention;  // "" = the capture's own attention.yaml
  std::string out;        // "" = CAPTURE/map
};

Settings settings(const fvp::cli::Args& args) {
  Settings s;
  try {
    s.map.mode = fvp::parseMapMode(args.get("mode"));
  } catch (const fvp::Error& e) {
    throw fvp::cli::UsageError(e.what());
  }
  s.map.coarse_resolution = args.number("coarse-resolution", fvp::mapResolutionRange());
  s.map.fine_resolution = args.number("fine-resolution", fvp::mapResolutionRange());
  s.map.max_range = args.number("max-range", fvp::Range::closed(-1e9, 1e6));
  if (!(s.map.coarse_resolution > 0) || !(s.map.fine_resolution > 0))
    throw fvp::cli::UsageError("resolutions must be positive");
  s.cloud.max_range = s.map.rangeLimit();
  s.cloud.stride = static_cast<int>(args.integer("stride", 1, 10000));
  if (s.cloud.stride < 1) throw fvp::cli::UsageError("--stride must be >= 1");
  if (args.has("attention")) s.attention = args.get("attention");
  if (args.has("out")) s.out = args.get("out");
  return s;
}

void process(const fs::path& root, const Settings& s) {
  const fvp::CaptureFolder capture = fvp::CaptureFolder::open(root);
  const fvp::AttentionRegion region =
      s.attention.empty() ? capture.attention() : fvp::readAttention(s.attention);
  const std::vector<fvp::FrameId> frames = capture.frames(fvp::Stream::Disparity);
  if (frames.empty())
    throw fvp::Error(capture.file("disparities"), "no disparity maps (run fvp-disparity first)");
  const fs::path region_file =
      s.attention.empty() ? capture.file("attention.yaml") : fs::path(s.attention);
  fvp::DualMap map = fvp::withFile(region_file, [&] { return fvp::DualMap(region, s.map); });
  std::size_t points = 0, roi_points = 0;
  for (const fvp::FrameId id : frames) {
    const fvp::LabeledCloud cloud = fvp::cloudFromFrame(capture, id, s.cloud);
    points += cloud.points.size();
    for (const auto label : cloud.roi) roi_points += label != 0;
    map.insert(cloud);
  }
  const fs::path out = s.out.empty() ? root / "map" : fs::path(s.out);
  fvp::writeMapFiles(map, out);
  std::cerr << root.string() << ": " << frames.size() << " frames, " << points << " points ("
            << roi_points << " ROI), " << fvp::roiVoxelCenters(map).size() << " ROI voxels, "
            << fvp::roiFrontierTargets(map).size() << " ROI frontiers, unknown in attention "
            << map.unknownVolumeInAttention() * 1e6 << " cm^3 -> " << out.string() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-map", [&] {
    fvp::cli::Args args(
        "fvp-map", "CAPTURE... [--attention attention.yaml] [-o MAPDIR] [options]",
        "Integrates every frame of a capture folder (disparities/, masks/ when present, poses/)\n"
        "into the map: each frame's point cloud with ROI labels (mask pixels), depth-edge pixels\n"
        "dropped, is inserted with OctoMap semantics; in dual mode rays walk a coarse OcTree\n"
        "outside the Attention Region sphere and a fine ROI octree inside it. Writes to MAPDIR\n"
        "(default CAPTURE/map): coarse.bt (standard OctoMap, opens in octovis), coarse.ot,\n"
        "fine.ot (ROI octree), roi.ply (ROI voxel centres) and map.yaml.");
    const Settings defaults;
    args.positionals("CAPTURE", 1, -1, "capture folders")
        .option("attention", "", "Attention Region file (default: CAPTURE/attention.yaml)")
        .option("out", "", "map folder to write (also -o; only with one CAPTURE)")
        .option("mode", "dual", "dual, single_coarse or single_fine")
        .option("coarse-resolution", fvp::cli::defaultText(defaults.map.coarse_resolution),
                "coarse tree voxel (metres)")
        .option("fine-resolution", fvp::cli::defaultText(defaults.map.fine_resolution),
                "fine ROI tree voxel (metres)")
        .option("max-range", fvp::cli::defaultText(defaults.map.max_range),
                "sensor max range (metres; <= 0: unlimited)")
        .option("stride", fvp::cli::defaultText(defaults.cloud.stride),
                "use every N-th pixel in both directions");
    args.parse(argc, argv);
    const Settings s = settings(args);
    if (!s.out.empty() && args.positional().size() > 1)
      throw fvp::cli::UsageError("-o MAPDIR takes a single CAPTURE");
    return fvp::cli::forEachFolder("fvp-map", args.positional(),
                                   [&](const fs::path& root) { process(root, s); });
  });
}
