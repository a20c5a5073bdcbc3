// fvp-run: the closed loop in simulation under a time budget -> a capture folder.
#include <cmath>
#include <cstdio>
#include <fvp/core/error.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <fvp/sim/scene.hpp>
#include <fvp/sim/sim_session.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace {

fvp::FixedCosts parseFixedCosts(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !(x >= 0 && x <= 3600))
      throw fvp::cli::UsageError("--fixed-costs takes four non-negative numbers: " + text);
    v.push_back(x);
  }
  if (v.size() != 4) throw fvp::cli::UsageError("--fixed-costs takes four numbers: " + text);
  fvp::FixedCosts f;
  f.sampling = v[0];
  f.gain = v[1];
  f.motion = v[2];
  f.map_update = v[3];
  return f;
}

/// Loads the workspace tree from `path`, or builds it and saves it there.
std::shared_ptr<const fvp::WorkspaceTree> workspaceTree(const std::string& path,
                                                        const fvp::SessionConfig& config) {
  if (path.empty()) return nullptr;
  if (std::filesystem::exists(path))
    return std::make_shared<fvp::WorkspaceTree>(fvp::WorkspaceTree::load(path));
  const auto urdf = config.urdf.empty() ? fvp::findDataFile("robots/ur5_slider.urdf") : config.urdf;
  std::cerr << "fvp-run: building the workspace tree (" << config.workspace_samples
            << " samples) into " << path << "\n";
  auto tree = std::make_shared<fvp::WorkspaceTree>(fvp::buildSessionWorkspace(
      fvp::RobotModel::load(urdf), config.workspace_samples, config.workspace_resolution));
  tree->save(path);
  return tree;
}

void printProgress(const fvp::StepRecord& step, const fvp::Budget& budget, int views) {
  char line[200];
  std::snprintf(line, sizeof line,
                "fvp-run: step %d, %d views, budget %.1f/%.1f s, %zu candidates, IG %.3f, "
                "unknown %.1f cm^3\n",
                step.step, views, budget.used(), budget.total(), step.candidates, step.ig,
                step.unknown_m3 * 1e6);
  std::cerr << line;
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-run", [&] {
    fvp::cli::Args args(
        "fvp-run",
        "--scene SCENE.yaml --planner NAME -o CAPTURE [--budget 120] [--seed N] "
        "[--compute-time measured|fixed]",
        "Runs one time-budgeted next-best-view session in simulation: the UR5 + slider stands\n"
        "in front of the tree facing the target cluster (robot side y < 0); an initial view\n"
        "finds the AprilTag and the Attention Region; then plan -> move (timed trajectory) ->\n"
        "capture (rendered with wind and noise) -> segment, disparity, integrate, until the\n"
        "budget is spent. The budget charges planner compute (sampling, IG, IK + motion\n"
        "planning, map updates; measured, or constants with --compute-time fixed), trajectory\n"
        "durations and --capture-latency per capture; rendering and the simulated camera are\n"
        "free. --planner is a Table I variant (fvp, nag-fvp, sm-fvp-lr, sm-fvp-hr, rvp-lr,\n"
        "rvp-hr, rs, eds: data/configs/NAME.yaml) or a config file. Writes a capture folder\n"
        "(images/left, disparities, masks, poses, camera_info), ground_truth.yaml,\n"
        "attention.yaml, the maps (coarse.bt, coarse.ot, fine.ot, roi.ply, map.yaml), run.csv\n"
        "(one row per step), planner.yaml and session.yaml.");
    const fvp::SessionConfig defaults;
    const fvp::FixedCosts& costs = defaults.fixed_costs;
    args.option("scene", "", "scene file (fvp-sim-scene)")
        .option("planner", "fvp", "planner variant name or config file")
        .option("out", "", "capture folder to write (also -o); must not hold frames")
        .option("budget", fvp::cli::defaultText(defaults.budget_s), "time budget, seconds")
        .option("seed", fvp::cli::defaultText(defaults.seed),
                "seed of the planner, motion planner, wind and noise")
        .option("compute-time", "measured", "measured | fixed (constants per compute phase)")
        .option("fixed-costs",
                fvp::cli::defaultText(costs.sampling) + "," + fvp::cli::defaultText(costs.gain) +
                    "," + fvp::cli::defaultText(costs.motion) + "," +
                    fvp::cli::defaultText(costs.map_update),
                "with --compute-time fixed: seconds per sampling round, IG round, motion "
                "attempt, map update")
        .option("capture-latency", fvp::cli::defaultText(defaults.capture_latency_s),
                "seconds charged per capture (calibrated: docs/design.md#capture-latency)")
        .option("joint-limits", "",
                "MoveIt joint_limits.yaml timing the robot's trajectories (default: the one "
                "beside the URDF, data/robots/joint_limits.yaml)")
        .option("disparity-margin", fvp::cli::defaultText(defaults.disparity_margin),
                "after the initial view, match stereo only in the image box of the Attention "
                "Region grown by this (metres) and within the map range; -1: whole frames")
        .option("scale", "1", "image scale relative to the 1440x1080 field camera")
        .option("stride", fvp::cli::defaultText(defaults.cloud_stride),
                "integrate every N-th pixel of each disparity into the map")
        .option("workspace", "",
                "workspace tree .bt (fvp-workspace); built and saved there when missing; "
                "default: built in memory")
        .option("workspace-samples", fvp::cli::defaultText(defaults.workspace_samples),
                "samples when building the workspace tree")
        .option("motion-time", fvp::cli::defaultText(defaults.motion.time_limit),
                "OMPL time limit per motion-planning attempt, seconds")
        .option("threads", fvp::cli::defaultText(defaults.threads), "IG threads (0 = all cores)")
        .flag("no-wind", "clusters stay at rest")
        .flag("no-noise", "noise-free images")
        .flag("right-images", "also write images/right")
        .flag("quiet", "no progress lines");
    args.parse(argc, argv);
    for (const char* required : {"scene", "out"})
      if (!args.has(required) || args.get(required).empty())
        throw fvp::cli::UsageError(std::string("--") + required + " is required");
    const double scale = args.number("scale");
    if (!(scale > 0.05 && scale <= 4)) throw fvp::cli::UsageError("--scale must be in (0.05, 4]");
    const long seed = args.seed("seed");
    if (seed < 0) throw fvp::cli::UsageError("--seed must not be negative");
    const double budget = args.number("budget", fvp::Range::nonNegative(86400));
    if (!(budget >= 0)) throw fvp::cli::UsageError("--budget must be >= 0");
    const long stride = args.integer("stride", 1, 10000);
    if (stride < 1) throw fvp::cli::UsageError("--stride must be >= 1");
    fvp::ComputeTime compute_time;
    try {
      compute_time = fvp::parseComputeTime(args.get("compute-time"));
    } catch (const fvp::Error& e) {
      throw fvp::cli::UsageError(e.problem());
    }

    fvp::SessionConfig config;
    config.planner = fvp::loadPlannerConfig(fvp::findPlannerConfig(args.get("planner")));
    config.output = args.get("out");
    config.budget_s = budget;
    config.compute_time = compute_time;
    config.fixed_costs = parseFixedCosts(args.get("fixed-costs"));
    config.capture_latency_s = args.number("capture-latency", fvp::Range::nonNegative(3600));
    if (args.has("joint-limits")) config.joint_limits = args.get("joint-limits");
    config.seed = static_cast<std::uint64_t>(seed);
    config.camera = fvp::StereoCamera::fieldDefault().scaled(scale);
    fvp::sim::SessionOptions sim;
    sim.render.wind = !args.has("no-wind");
    sim.render.noise = !args.has("no-noise");
    config.cloud_stride = static_cast<int>(stride);
    config.disparity_margin = args.number("disparity-margin", fvp::Range::nonNegative(1));
    config.write_right_images = args.has("right-images");
    config.workspace_samples =
        static_cast<std::uint64_t>(args.integer("workspace-samples", 1, fvp::kMaxWorkspaceSamples));
    config.motion.time_limit = args.number("motion-time", fvp::Range::positive(3600));
    config.threads = static_cast<unsigned>(std::max(0L, args.integer("threads", 0, 1024)));
    int views = 0;
    if (!args.has("quiet"))
      config.progress = [&views](const fvp::StepRecord& step, const fvp::Budget& b) {
        views += step.frame >= 0;
        printProgress(step, b, views);
      };
    const fvp::sim::Scene scene = fvp::sim::readScene(args.get("scene"));
    config.workspace = workspaceTree(args.has("workspace") ? args.get("workspace") : "", config);

    const fvp::RunResult r = fvp::runSession(scene, config, sim);
    std::fprintf(stderr,
                 "fvp-run: %s: %d views, %zu candidates evaluated, %d motion attempts, budget "
                 "%.1f/%.1f s (%s), unknown in the Attention Region %.1f -> %.1f cm^3, wall "
                 "%.0f s\n",
                 config.planner.name.c_str(), r.views, r.candidates, r.attempts, r.budget_used_s,
                 r.budget_s, fvp::toString(r.stop_reason), r.initial_unknown_m3 * 1e6,
                 r.final_unknown_m3 * 1e6, r.wall_s);
    return 0;
  });
}
