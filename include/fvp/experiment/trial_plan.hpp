#pragma once
// The trials of a Table I experiment (docs/design.md#simulator; paper section VI):
// for each tree topology and trial index one seeded scene, and every planner
// variant run on the same scenes.

#include <cstdint>
#include <filesystem>
#include <fvp/experiment/shard.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fvp::experiment {

/// The eight planner variants of Table I, in the table's column order (names
/// of their data/configs/*.yaml).
const std::vector<std::string>& tableMethods();

struct ExperimentOptions {
  std::vector<std::string> methods = tableMethods();
  std::vector<std::string> topologies = {"spindle", "central-leader", "bi-axis"};
  int trials = 16;        // per topology
  double budget_s = 120;  // planning + execution budget of Table I
  /// More budgets to score every trial at (curves.csv, a Table I each). A
  /// trial runs once, at the largest budget, and is sized on the prefix of
  /// its frames within each smaller one (fvp/experiment/budget_prefix.hpp).
  std::vector<double> budgets;
  /// MoveIt joint_limits.yaml of the robot; empty: the session's default.
  std::filesystem::path joint_limits;
  /// Seconds charged per capture; none: the session's default.
  std::optional<double> capture_latency_s;
  int jobs = 2;                           // trials run at once
  std::uint64_t seed = 2023;              // base seed: scene seeds derive from it
  std::string compute_time = "measured";  // how planner compute is charged
  /// Keep each finished trial's images, disparities and masks (about 0.5 GB
  /// per FVP trial; the paper preset would need well over 100 GB). Without
  /// it a finished trial keeps its tables, poses, maps and logs.
  bool keep_frames = false;
  Shard shard;  // the part of the plan this process runs (default: all of it)
};

/// Every budget scored, ascending and distinct: budget_s and budgets.
std::vector<double> scoredBudgets(const ExperimentOptions& options);
/// The budget each trial runs at: the largest scored one.
double runBudget(const ExperimentOptions& options);

/// "paper": 3 topologies x 16 trials, 120 s (Table I). "quick": 3 topologies x
/// 1 trial. fvp::Error on another name.
ExperimentOptions preset(const std::string& name);

struct Trial {
  std::string method;
  std::string topology;
  std::string foliage;  // low, medium, high: cycles with trial index and topology
  int index = 0;        // trial within its topology
  std::uint64_t scene_seed = 0;

  /// "spindle-03" : the scene's name, shared by every method.
  std::string sceneName() const;
  /// RESULTS/trials/<method>/<scene>.
  std::filesystem::path folder(const std::filesystem::path& results) const;
};

/// Every (scene, method) pair, scenes outermost so that an interrupted run has
/// compared all methods on the scenes it finished. fvp::Error on a topology
/// other than spindle, central-leader and bi-axis.
std::vector<Trial> planTrials(const ExperimentOptions& options);

}  // namespace fvp::experiment
