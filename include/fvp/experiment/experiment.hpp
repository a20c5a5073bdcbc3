#pragma once
// The Table I experiment harness: runs every trial of a plan (one trial per
// job at a time), resumably, and pools the results per planner variant.
//
// Resumable: a trial is done when its folder holds metrics.json (written
// atomically, last). A trial folder without it is an interrupted trial: it is
// wiped and run again. Killing the harness loses at most the trials running.
// Shards (options.shard) of one plan can run at once, on several nodes, over
// one results folder: a trial runs under its TrialLock into a staged folder.

#include <filesystem>
#include <functional>
#include <fvp/experiment/results_table.hpp>
#include <fvp/experiment/trial_plan.hpp>
#include <fvp/sizing/metrics.hpp>
#include <string>
#include <vector>

namespace fvp::experiment {

/// Runs one trial into `folder` (an empty folder), leaving a capture folder
/// with sizes.csv, ground_truth.yaml and, last, metrics.json. Throws on failure.
using TrialRunner = std::function<void(const Trial& trial, const std::filesystem::path& folder,
                                       const ExperimentOptions& options)>;

/// What one finished trial gave at one budget.
struct TrialResult {
  Trial trial;
  double budget_s = 0;
  Evaluation evaluation;
  Metrics metrics;
  int views = 0;
};

/// Reads a finished trial back from its folder (sizes.csv + ground_truth.yaml;
/// views from prefix.yaml, session.yaml or the poses), scored at `budget_s`.
TrialResult readTrialResult(const Trial& trial, const std::filesystem::path& folder,
                            double budget_s);

/// One Table I: every method's pooled metrics at one budget.
struct BudgetTable {
  double budget_s = 0;
  std::vector<MethodColumn> columns;  // in options.methods order
};

struct ExperimentReport {
  std::vector<TrialResult> trials;    // finished trials at options.budget_s, in plan order
  std::vector<MethodColumn> columns;  // Table I at options.budget_s
  std::vector<BudgetTable> budgets;   // every scored budget, ascending
  std::vector<std::string> failures;  // "method scene: error" of trials that failed
};

/// Runs the plan's missing trials with `runner`, `options.jobs` at a time,
/// showing a progress bar on stderr, then pools and writes RESULTS/table.md,
/// table.csv (Table I at options.budget_s), trials.csv (a row per trial and
/// scored budget) and one predicted-vs-true plot per method
/// (plots/<method>.svg). With options.budgets also tables/table-<t>.md and
/// .csv per budget, curves.csv and plots/curves-mp.svg, curves-mape.svg.
/// A failing trial is reported and skipped.
ExperimentReport runExperiment(const ExperimentOptions& options,
                               const std::filesystem::path& results, const TrialRunner& runner);

/// Pools finished trials per method and writes the table files (used by
/// runExperiment; callable alone to re-tabulate existing results).
ExperimentReport tabulate(const ExperimentOptions& options, const std::filesystem::path& results);

}  // namespace fvp::experiment
