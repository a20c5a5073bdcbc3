// fvp-experiment: the paper's Table I, every planner variant over many
// simulated trials, resumable.
#include <cmath>
#include <cstdlib>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/experiment/subprocess.hpp>
#include <fvp/experiment/trial_runner.hpp>
#include <fvp/io/csv.hpp>
#include <iostream>
#include <sstream>

#include "cli.hpp"

namespace {

using namespace fvp::experiment;

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::vector<double> budgetList(const std::string& text) {
  std::vector<double> budgets;
  for (const std::string& item : splitList(text)) {
    const std::optional<double> budget = fvp::parseFinite(item);
    if (!budget || !(*budget > 0))
      throw fvp::cli::UsageError("--budgets takes positive seconds separated by commas: " + text);
    budgets.push_back(*budget);
  }
  return budgets;
}

// What a trial runs with besides its scene: shared by the harness and the
// child process that runs one trial.
void readTrialOptions(const fvp::cli::Args& args, ExperimentOptions& options) {
  if (args.has("budget")) options.budget_s = args.number("budget", fvp::Range::positive(86400));
  if (args.has("budgets")) options.budgets = budgetList(args.get("budgets"));
  if (args.has("joint-limits")) options.joint_limits = args.get("joint-limits");
  if (args.has("capture-latency"))
    options.capture_latency_s = args.number("capture-latency", fvp::Range::nonNegative(3600));
  options.compute_time = args.get("compute-time");
}

ExperimentOptions optionsFrom(const fvp::cli::Args& args) {
  ExperimentOptions options = preset(args.get("preset"));
  if (args.has("methods")) options.methods = splitList(args.get("methods"));
  if (args.has("topologies")) options.topologies = splitList(args.get("topologies"));
  if (args.has("trials")) options.trials = static_cast<int>(args.integer("trials", 1, 100000));
  if (args.has("jobs")) options.jobs = static_cast<int>(args.integer("jobs", 1, 1024));
  readTrialOptions(args, options);
  options.seed = static_cast<std::uint64_t>(args.seed("seed"));
  options.keep_frames = args.has("keep-frames");
  if (args.has("shard")) {
    const auto shard = parseShard(args.get("shard"));
    if (!shard)
      throw fvp::cli::UsageError("--shard must be I/N with 0 <= I < N, not '" + args.get("shard") +
                                 "'");
    options.shard = *shard;
  }
  if (options.trials < 1 || options.jobs < 1 || !(options.budget_s > 0))
    throw fvp::cli::UsageError("--trials, --jobs and --budget must be positive");
  return options;
}

// The arguments that make a child process run exactly one trial.
std::vector<std::string> childArguments(const Trial& trial, const std::filesystem::path& folder,
                                        const ExperimentOptions& options) {
  std::vector<std::string> arguments = {currentExecutable().string(),
                                        "--run-trial",
                                        folder.string(),
                                        "--method",
                                        trial.method,
                                        "--topology",
                                        trial.topology,
                                        "--foliage",
                                        trial.foliage,
                                        "--scene-seed",
                                        std::to_string(trial.scene_seed),
                                        "--index",
                                        std::to_string(trial.index),
                                        "--budget",
                                        fvp::formatNumber(options.budget_s),
                                        "--compute-time",
                                        options.compute_time};
  if (!options.budgets.empty()) {
    std::string list;
    for (const double budget : options.budgets)
      list += (list.empty() ? "" : ",") + fvp::formatNumber(budget);
    arguments.insert(arguments.end(), {"--budgets", list});
  }
  if (!options.joint_limits.empty())
    arguments.insert(arguments.end(), {"--joint-limits", options.joint_limits.string()});
  if (options.capture_latency_s)
    arguments.insert(arguments.end(),
                     {"--capture-latency", fvp::formatNumber(*options.capture_latency_s)});
  return arguments;
}

void runOneTrial(const fvp::cli::Args& args) {
  ExperimentOptions options = preset("quick");
  readTrialOptions(args, options);
  Trial trial{args.get("method"), args.get("topology"), args.get("foliage"),
              static_cast<int>(args.integer("index")),
              static_cast<std::uint64_t>(std::stoull(args.get("scene-seed")))};
  TrialSettings settings;
  settings.workspace = defaultWorkspace();
  runTrial(trial, args.get("run-trial"), options, settings);
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-experiment", [&] {
    fvp::cli::Args args(
        "fvp-experiment", "--preset paper|quick -o RESULTS [options]",
        "Runs the paper's Table I: for each tree topology and trial, one seeded scene; every\n"
        "planner variant runs on the same scenes (fvp-run -> fvp-size -> fvp-eval), one trial\n"
        "per job at a time, each in its own process (log: <trial>/trial.log). Resumable: a\n"
        "trial whose metrics.json exists is skipped, an interrupted one is redone. Writes\n"
        "RESULTS/table.md (Table I layout, the paper's figures beside ours), table.csv,\n"
        "trials.csv, plots/<method>.svg and trials/<method>/<scene>/ capture folders\n"
        "(their images, disparities and masks are dropped unless --keep-frames).\n"
        "presets: paper = 3 topologies x 16 trials, 120 s; quick = 3 topologies x 1 trial.");
    const ExperimentOptions defaults;
    args.option("preset", "quick", "paper | quick")
        .option("out", "", "results folder (also -o)")
        .option("methods", "", "comma-separated variants (default: all eight of Table I)")
        .option("topologies", "", "comma-separated topologies (default: all three)")
        .option("trials", "", "trials per topology (overrides the preset)")
        .option("budget", "",
                "seconds per trial of Table I (default: the preset's, " +
                    fvp::cli::defaultText(defaults.budget_s) + ")")
        .option("jobs", "",
                "trials run at once (default " + fvp::cli::defaultText(defaults.jobs) + ")")
        .option("seed", fvp::cli::defaultText(defaults.seed), "base seed of the scenes")
        .option("budgets", "",
                "comma-separated budgets to score too (e.g. 30,60,120,240): each trial runs at "
                "the largest and is sized on its frames within each; writes curves.csv, "
                "plots/curves-*.svg and tables/")
        .option("joint-limits", "",
                "MoveIt joint_limits.yaml timing the robot (default: data/robots/"
                "joint_limits.yaml; joint_limits_fast.yaml is the fast sensitivity set)")
        .option("capture-latency", "", "seconds charged per capture (default: fvp-run's)")
        .option("compute-time", "measured", "measured | fixed planner compute charging")
        .flag("keep-frames", "keep each trial's images, disparities and masks (~0.5 GB a trial)")
        .flag("tabulate", "only re-tabulate the finished trials")
        .option("shard", "", "I/N: run only the trials whose place in the plan is I mod N")
        // One trial in this process (used by the harness for its child processes).
        .option("run-trial", "", "internal: run one trial into this folder")
        .option("method", "", "internal, with --run-trial")
        .option("topology", "", "internal, with --run-trial")
        .option("foliage", "", "internal, with --run-trial")
        .option("scene-seed", "", "internal, with --run-trial")
        .option("index", "0", "internal, with --run-trial");
    args.parse(argc, argv);

    if (args.has("run-trial") && !args.get("run-trial").empty()) {
      runOneTrial(args);
      return 0;
    }
    if (!args.has("out") || args.get("out").empty())
      throw fvp::cli::UsageError("-o RESULTS is required");
    const ExperimentOptions options = optionsFrom(args);
    const std::filesystem::path results = args.get("out");
    const TrialRunner inChildProcess = [](const Trial& trial, const std::filesystem::path& folder,
                                          const ExperimentOptions& o) {
      const auto log = folder / "trial.log";
      const int status = runProcess(childArguments(trial, folder, o), log);
      if (status != 0)
        throw fvp::Error(log, "trial exited with " + std::to_string(status) + ": " + lastLine(log));
    };
    const ExperimentReport report = args.has("tabulate")
                                        ? tabulate(options, results)
                                        : runExperiment(options, results, inChildProcess);
    std::cout << tableMarkdown(report.columns);
    for (const auto& failure : report.failures) std::cerr << "fvp-experiment: " << failure << "\n";
    std::cout << "results: " << (results / "table.md").string() << ", plots in "
              << (results / "plots").string() << "\n";
    return report.failures.empty() ? 0 : 1;
  });
}
