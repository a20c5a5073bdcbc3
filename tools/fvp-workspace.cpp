// fvp-workspace: sample random joint configurations of the robot and write the
// camera positions of the self-collision-free ones as a workspace tree (.bt).

#include <chrono>
#include <cstdio>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace {

int run(int argc, char** argv) {
  fvp::cli::Args args("fvp-workspace", "--urdf ROBOT.urdf -o workspace.bt [options]",
                      "Samples random joint configurations of the robot (uniform within the\n"
                      "joint limits), keeps those free of self-collision, and marks the voxel of\n"
                      "each camera position (left optical frame) in an octree, in the robot's\n"
                      "base (slider base) frame. The same seed gives the same tree for any\n"
                      "number of threads.");
  const fvp::WorkspaceOptions defaults;
  args.option("urdf", "", "robot URDF (e.g. data/robots/ur5_slider.urdf)")
      .option("output", "", "output workspace tree, OctoMap binary .bt (also -o)")
      .option("samples", fvp::cli::defaultText(defaults.samples),
              "joint configurations to sample (at most 10^9)")
      .option("resolution", fvp::cli::defaultText(defaults.resolution),
              "voxel edge, metres, in [0.001, 1]")
      .option("seed", fvp::cli::defaultText(defaults.seed), "random seed")
      .option("threads", fvp::cli::defaultText(defaults.threads), "worker threads (0 = all cores)")
      .flag("quiet", "no progress line");
  args.parse(argc, argv);

  const long samples = args.integer("samples", 1, fvp::kMaxWorkspaceSamples);
  const long seed = args.seed("seed");
  const long threads = args.integer("threads", 0, 1024);
  const double resolution = args.number("resolution", fvp::workspaceResolutionRange());
  if (samples < 1) throw fvp::cli::UsageError("--samples must be at least 1");
  if (seed < 0) throw fvp::cli::UsageError("--seed must not be negative");
  if (threads < 0) throw fvp::cli::UsageError("--threads must not be negative");
  if (!(resolution > 0.0)) throw fvp::cli::UsageError("--resolution must be positive");
  const std::string urdf = args.get("urdf");
  const std::string output = args.get("output");

  const fvp::RobotModel model = fvp::RobotModel::load(urdf);
  fvp::WorkspaceOptions options;
  options.samples = static_cast<std::uint64_t>(samples);
  options.resolution = resolution;
  options.seed = static_cast<std::uint64_t>(seed);
  options.threads = static_cast<unsigned>(threads);
  const bool quiet = args.has("quiet");
  if (!quiet)
    options.progress = [](std::uint64_t done, std::uint64_t total) {
      std::fprintf(stderr, "\rfvp-workspace: %llu / %llu samples (%.0f%%)",
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                   100.0 * static_cast<double>(done) / static_cast<double>(total));
      std::fflush(stderr);
    };
  fvp::WorkspaceStats stats;
  const fvp::WorkspaceTree tree = fvp::WorkspaceTree::build(model, options, &stats);
  if (!quiet) std::fprintf(stderr, "\n");
  tree.save(output);
  std::printf("%s: %llu samples, %llu self-collision-free, %zu voxels of %.3f m, %.1f s\n",
              output.c_str(), static_cast<unsigned long long>(stats.samples),
              static_cast<unsigned long long>(stats.collision_free), stats.voxels, resolution,
              stats.seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-workspace", [&] { return run(argc, argv); });
}
