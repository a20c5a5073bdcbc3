// fvp-plan: one planning step on files: map + Attention Region + current
// camera pose -> ranked viewpoint candidates (for robots driven by other code).
#include <cstdio>
#include <fvp/core/error.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/pose_io.hpp>
#include <fvp/map/map_files.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.hpp"

namespace {

Eigen::Vector3d parseVector(const std::string& text, const std::string& option) {
  std::stringstream in(text);
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',')
    throw fvp::cli::UsageError("--" + option + " takes x,y,z: " + text);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-plan", [&] {
    fvp::cli::Args args(
        "fvp-plan",
        "MAPDIR --attention attention.yaml --pose current.yaml -o viewpoints.csv [options]",
        "One planning step on files: loads the map (MAPDIR as written by fvp-map or fvp-run),\n"
        "samples viewpoint candidates with the planner variant (ROI frontier targets and\n"
        "Fibonacci caps for FVP), drops those outside the workspace tree (--workspace, with the\n"
        "robot's base pose --base), scores them (IG, distance cost, utility) from the current\n"
        "camera pose and writes them ranked as the planner would try them:\n"
        "rank,x,y,z,qw,qx,qy,qz,target_x,target_y,target_z,distance,ig,cost,utility.\n"
        "Partial spheres face the robot side: --side, else the tag's facing direction from\n"
        "attention.yaml, else the direction to the current camera.");
    args.positionals("MAPDIR", 1, 1, "map folder (coarse.bt / fine.ot / map.yaml)")
        .option("attention", "", "attention.yaml (Attention Region)")
        .option("pose", "", "current camera pose (left optical frame to world) YAML")
        .option("out", "", "viewpoints.csv to write (also -o)")
        .option("planner", "fvp", "planner variant name or config file")
        .option("camera", "", "capture folder whose camera_info to use (default: field camera)")
        .option("workspace", "", "workspace tree .bt (robot base frame)")
        .option("base", "", "robot base pose YAML (world <- slider base), with --workspace")
        .option("side", "", "direction from the scene toward the robot, x,y,z")
        .option("poses", "", "also write the ranked poses as a pose list YAML")
        .option("seed", "0", "sampling seed")
        .option("threads", "0", "IG threads (0 = all cores)")
        .option("top", "0", "write only the best N (0 = all)")
        .option("fruitlets", "",
                "fruitlets.csv of a session (fvp-whole: the fruitlets to score against; every "
                "view then costs 1 s, as fvp-plan knows no joints)");
    args.parse(argc, argv);
    for (const char* required : {"attention", "pose", "out"})
      if (!args.has(required) || args.get(required).empty())
        throw fvp::cli::UsageError(std::string("--") + required + " is required");
    const long seed = args.seed("seed"), top = args.integer("top", 0, 100000000);
    if (seed < 0 || top < 0) throw fvp::cli::UsageError("--seed and --top must not be negative");
    const bool has_ws = args.has("workspace") && !args.get("workspace").empty();
    const bool has_base = args.has("base") && !args.get("base").empty();
    if (has_ws != has_base) throw fvp::cli::UsageError("--workspace and --base go together");

    const fvp::PlannerConfig config =
        fvp::loadPlannerConfig(fvp::findPlannerConfig(args.get("planner")));
    const fvp::DualMap map = fvp::readMapFiles(args.positional().front());
    const fvp::AttentionRegion attention = fvp::readAttention(args.get("attention"));
    const fvp::Pose current = fvp::readPose(args.get("pose"));
    const fvp::StereoCamera camera = args.has("camera") && !args.get("camera").empty()
                                         ? fvp::CaptureFolder::open(args.get("camera")).camera()
                                         : fvp::StereoCamera::fieldDefault();
    std::optional<fvp::WorkspaceTree> workspace;
    if (has_ws) {
      workspace = fvp::WorkspaceTree::load(args.get("workspace"));
      workspace->setBasePose(fvp::readPose(args.get("base")));
    }
    const Eigen::Vector3d side = args.has("side") && !args.get("side").empty()
                                     ? parseVector(args.get("side"), "side")
                                     : fvp::robotSideOf(attention, current);
    fvp::WholeViewInputs whole;
    if (args.has("fruitlets") && !args.get("fruitlets").empty())
      whole.tracks = fvp::readFruitletsCsv(args.get("fruitlets"));
    fvp::ViewpointPlanner planner(config, attention, side, static_cast<std::uint64_t>(seed));
    const fvp::ProposalRound round = planner.propose(
        map, camera, current, workspace ? &*workspace : nullptr,
        static_cast<unsigned>(std::max(0L, args.integer("threads", 0, 1024))), false, whole);
    std::vector<fvp::Candidate> ranked = fvp::rankCandidates(round.candidates);
    if (top > 0 && ranked.size() > static_cast<std::size_t>(top)) ranked.resize(top);
    fvp::writeViewpointsCsv(args.get("out"), ranked);
    if (args.has("poses") && !args.get("poses").empty()) {
      std::vector<fvp::Pose> poses;
      for (const auto& c : ranked) poses.push_back(c.pose);
      fvp::writePoseList(args.get("poses"), poses);
    }
    std::fprintf(stderr,
                 "fvp-plan: %s: %zu ROI frontier targets%s, %zu sampled, %zu in the workspace, "
                 "best utility %.4f\n",
                 config.name.c_str(), round.targets,
                 round.fallback ? " (sampled around the region)" : "", round.sampled,
                 round.candidates.size(), ranked.empty() ? 0.0 : ranked.front().utility);
    return 0;
  });
}
