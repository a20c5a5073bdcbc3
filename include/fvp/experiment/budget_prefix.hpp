#pragma once
// Results against the time budget without a session per budget: a trial runs
// once, at the largest budget, and is then sized and scored on each prefix of
// its frames, the frames it had captured within a smaller budget t.
//
// A prefix at t is what a session run with budget t takes, frame for frame,
// whenever the planner never looks at the budget it has left (true of every
// variant here) and compute is charged as constants (--compute-time fixed):
// a session stops before the first move whose trajectory, capture and map
// update would overrun t, and up to there both sessions made the same
// choices. With measured compute the two can differ by the boundary frame,
// since the stop rule estimates the next map update from the last one.

#include <filesystem>
#include <fvp/io/capture_folder.hpp>
#include <fvp/planning/run_log.hpp>
#include <vector>

namespace fvp::experiment {

/// Frames of a session (run.csv rows) captured within `budget_s`: those whose
/// step ended with at most `budget_s` of the budget used.
std::vector<FrameId> framesWithinBudget(const std::vector<StepRecord>& steps, double budget_s);

/// TRIAL/budget-<t>: where the prefix of a trial at budget t is sized.
std::filesystem::path prefixFolder(const std::filesystem::path& trial, double budget_s);

/// Lays out the prefix of the capture folder `trial` at `budget_s` as a
/// capture folder of its own (camera_info, attention.yaml, ground_truth.yaml
/// and the prefix's frames, hard-linked, or copied where links fail), and
/// writes prefix.yaml there (budget_s, views). Returns the folder.
std::filesystem::path writeBudgetPrefix(const std::filesystem::path& trial, double budget_s);

/// The views of a prefix folder, from its prefix.yaml.
int prefixViews(const std::filesystem::path& prefix);

}  // namespace fvp::experiment
