// fvp-step: one step of a robot-driven session on a capture folder: integrate
// the new frame, plan the next move, write CAPTURE/next.yaml.
#include <climits>
#include <cmath>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/pose_io.hpp>
#include <fvp/planning/folder_step.hpp>
#include <iostream>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;

// The options that shape the session: given on the first call, kept in
// CAPTURE/fvp-step.yaml, and the same on every later call.
const char* const kSettings[] = {
    "planner",      "budget", "seed", "compute-time", "capture-latency",  "workspace",
    "joint-limits", "base",   "urdf", "stride",       "disparity-margin", "threads"};

using Settings = std::map<std::string, std::string>;

fs::path settingsFile(const fs::path& capture) { return capture / "fvp-step.yaml"; }

/// The first call's settings from the flags; later calls' from the folder,
/// where a flag given again must agree.
Settings settingsOf(const fvp::cli::Args& args, const fs::path& capture) {
  Settings settings;
  if (!fs::exists(settingsFile(capture))) {
    for (const char* name : kSettings)
      if (args.has(name)) settings[name] = args.get(name);
    return settings;
  }
  for (const auto& entry : fvp::loadYamlFile(settingsFile(capture)))
    settings[entry.first.as<std::string>()] = entry.second.as<std::string>();
  for (const char* name : kSettings)
    if (args.given(name) && settings[name] != args.get(name))
      throw fvp::cli::UsageError("--" + std::string(name) + " " + args.get(name) +
                                 " differs from this session's " + settings[name] + " (" +
                                 settingsFile(capture).string() + ")");
  return settings;
}

double finiteNumber(const Settings& s, const std::string& name) {
  const std::optional<double> value = fvp::parseFinite(s.at(name));
  if (!value) throw fvp::cli::UsageError("--" + name + " must be a finite number: " + s.at(name));
  return *value;
}

fvp::SessionConfig sessionConfig(const Settings& s, const fs::path& capture) {
  fvp::SessionConfig config;
  config.output = capture;
  config.planner = fvp::loadPlannerConfig(fvp::findPlannerConfig(s.at("planner")));
  config.budget_s = finiteNumber(s, "budget");
  const std::optional<long long> seed = fvp::parseInteger(s.at("seed"), 0, LLONG_MAX);
  if (!seed) throw fvp::cli::UsageError("--seed must be an integer >= 0: " + s.at("seed"));
  config.seed = static_cast<std::uint64_t>(*seed);
  try {
    config.compute_time = fvp::parseComputeTime(s.at("compute-time"));
  } catch (const fvp::Error& e) {
    throw fvp::cli::UsageError(e.problem());
  }
  config.capture_latency_s = finiteNumber(s, "capture-latency");
  config.cloud_stride = static_cast<int>(finiteNumber(s, "stride"));
  config.disparity_margin = finiteNumber(s, "disparity-margin");
  config.threads = static_cast<unsigned>(finiteNumber(s, "threads"));
  if (!(config.budget_s > 0) || config.capture_latency_s < 0 || config.cloud_stride < 1)
    throw fvp::cli::UsageError("--budget must be > 0, --capture-latency >= 0, --stride >= 1");
  if (s.count("urdf")) config.urdf = s.at("urdf");
  if (s.count("joint-limits")) config.joint_limits = s.at("joint-limits");
  config.workspace = std::make_shared<fvp::WorkspaceTree>(
      fvp::WorkspaceTree::load(s.count("workspace") ? fs::path(s.at("workspace"))
                                                    : fvp::findDataFile("robots/workspace.bt")));
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-step", [&] {
    const fvp::SessionConfig defaults;
    fvp::cli::Args args(
        "fvp-step", "CAPTURE [--planner NAME] [--budget S] [--workspace W] [--joint-limits F]",
        "One step of a next-best-view session driven by a robot through files. The robot\n"
        "writes each frame into CAPTURE (images/left and images/right, or disparities, masks\n"
        "optional, and poses/, as any capture folder) and calls fvp-step: it computes what\n"
        "the new frame lacks (disparity, masks), integrates it into the map, plans the next\n"
        "view and writes CAPTURE/next.yaml: status: move with the next camera pose, the joint\n"
        "names and the timed trajectory from the robot's joints, or status: done with the\n"
        "reason. The first call needs frame 000000 to show the tag (it finds the target and\n"
        "the Attention Region). The map and the planner's state stay in CAPTURE/fvp-step/,\n"
        "the settings below as the first call set them in CAPTURE/fvp-step.yaml. Exit 1 on\n"
        "a frame without a pose, frames that changed or vanished after they were\n"
        "integrated, or two new frames.");
    args.positionals("CAPTURE", 1, 1, "the capture folder the robot writes")
        .option("planner", "fvp", "planner variant name or config file")
        .option("budget", fvp::cli::defaultText(defaults.budget_s), "time budget, seconds")
        .option("seed", fvp::cli::defaultText(defaults.seed),
                "seed of the planner and motion planner")
        .option("compute-time", fvp::computeTimeName(defaults.compute_time), "measured | fixed")
        .option("capture-latency", fvp::cli::defaultText(defaults.capture_latency_s),
                "seconds charged per capture")
        .option("workspace", "", "workspace tree .bt (default: data/robots/workspace.bt)")
        .option("joint-limits", "", "MoveIt joint_limits.yaml (default: beside the URDF)")
        .option("urdf", "", "robot URDF (default: data/robots/ur5_slider.urdf)")
        .option("base", "", "robot base pose YAML, world <- slider base (default: identity)")
        .option("stride", fvp::cli::defaultText(defaults.cloud_stride),
                "integrate every N-th pixel of each disparity")
        .option("disparity-margin", fvp::cli::defaultText(defaults.disparity_margin),
                "match stereo only near the Attention Region (metres); -1: whole frames")
        .option("threads", fvp::cli::defaultText(defaults.threads), "IG threads (0 = all cores)");
    args.parse(argc, argv);
    const fs::path capture = args.positional().front();
    if (!fs::is_directory(capture)) throw fvp::Error(capture, "is not a folder");
    const Settings settings = settingsOf(args, capture);
    const fvp::Pose base =
        settings.count("base") ? fvp::readPose(settings.at("base")) : fvp::Pose::Identity();
    const fvp::FolderStep step = fvp::stepFolder(sessionConfig(settings, capture), base);
    for (const std::string& warning : step.warnings) std::cerr << "fvp-step: " << warning << "\n";
    if (!fs::exists(settingsFile(capture))) {
      YAML::Node node;
      for (const auto& [name, value] : settings) node[name] = value;
      fvp::writeYamlFile(settingsFile(capture), node);
    }
    if (step.integrated < 0)
      std::cerr << "fvp-step: no new frame; " << (capture / "next.yaml").string() << " stands\n";
    else
      std::cerr << "fvp-step: integrated frame " << step.integrated << "; "
                << (step.done ? "done (" + step.reason + ")" : std::string("next move planned"))
                << " -> " << (capture / "next.yaml").string() << "\n";
    return 0;
  });
}
