#include <atomic>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/progress.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/experiment/budget_curves.hpp>
#include <fvp/experiment/budget_prefix.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/experiment/staged_folder.hpp>
#include <fvp/experiment/trial_lock.hpp>
#include <fvp/experiment/trial_runner.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/sizing/size_plot.hpp>
#include <iostream>
#include <mutex>
#include <thread>

namespace fvp::experiment {
namespace fs = std::filesystem;

namespace {

bool finished(const fs::path& folder) { return fs::exists(folder / "metrics.json"); }

// Views a trial took within its budget: the prefix's count, session.yaml's
// (fvp-run), else its poses.
int viewsOf(const fs::path& folder) {
  if (fs::exists(folder / "prefix.yaml")) return prefixViews(folder);
  if (fs::exists(folder / "session.yaml"))
    return required<int>(loadYamlFile(folder / "session.yaml"), "views", folder / "session.yaml");
  return static_cast<int>(CaptureFolder::open(folder).frames(Stream::Pose).size());
}

void writeTrialsCsv(const fs::path& file, const std::vector<TrialResult>& trials) {
  CsvTable table({"method", "topology", "foliage", "trial", "scene_seed", "budget_s", "views", "gt",
                  "matched", "sized", "mp", "mae_mm", "mape", "r2"});
  for (const TrialResult& r : trials) {
    const auto number = [](double v) { return std::isfinite(v) ? formatNumber(v) : "nan"; };
    table.addRow({r.trial.method, r.trial.topology, r.trial.foliage, std::to_string(r.trial.index),
                  std::to_string(r.trial.scene_seed), number(r.budget_s), std::to_string(r.views),
                  std::to_string(r.metrics.gt), std::to_string(r.metrics.matched),
                  std::to_string(r.evaluation.sized), number(r.metrics.mp),
                  number(r.metrics.mae_mm), number(r.metrics.mape), number(r.metrics.r2)});
  }
  table.write(file);
}

// Where a finished trial's result at `budget` lies: the trial itself at the
// budget it ran at, else its prefix.
fs::path scoredFolder(const fs::path& trial, double budget, double run_budget) {
  return budget < run_budget ? prefixFolder(trial, budget) : trial;
}

void writeTable(const fs::path& stem, const std::vector<MethodColumn>& columns) {
  writeTableCsv(fs::path(stem).concat(".csv"), columns);
  writeTextAtomic(fs::path(stem).concat(".md"), tableMarkdown(columns));
}

}  // namespace

TrialResult readTrialResult(const Trial& trial, const fs::path& folder, double budget_s) {
  TrialResult result;
  result.trial = trial;
  result.budget_s = budget_s;
  result.evaluation =
      evaluateSizes(readSizes(folder / "sizes.csv"), readGroundTruth(folder / "ground_truth.yaml"));
  result.metrics = metricsOf(result.evaluation);
  result.views = viewsOf(folder);
  return result;
}

ExperimentReport tabulate(const ExperimentOptions& options, const fs::path& results) {
  const std::vector<double> budgets = scoredBudgets(options);
  const double run_budget = budgets.back();
  std::vector<TrialResult> scored;  // every finished trial at every budget
  for (const Trial& trial : planTrials(options)) {
    const fs::path folder = trial.folder(results);
    if (!finished(folder)) continue;
    for (const double budget : budgets)
      scored.push_back(readTrialResult(trial, scoredFolder(folder, budget, run_budget), budget));
  }
  const std::vector<CurvePoint> curves = budgetCurves(scored, options.methods, budgets);

  ExperimentReport report;
  for (const double budget : budgets) {
    BudgetTable table{budget, {}};
    for (const CurvePoint& point : curves)
      if (point.budget_s == budget) table.columns.push_back(point.column);
    report.budgets.push_back(table);
    if (budget == options.budget_s) report.columns = table.columns;
  }
  for (const TrialResult& r : scored)
    if (r.budget_s == options.budget_s) report.trials.push_back(r);
  for (const std::string& method : options.methods) {
    std::vector<Evaluation> evaluations;
    for (const TrialResult& r : report.trials)
      if (r.trial.method == method) evaluations.push_back(r.evaluation);
    writeTextAtomic(
        results / "plots" / (method + ".svg"),
        sizePlotSvg(poolEvaluations(evaluations).matches, method + " vs. simulated sizes"));
  }
  writeTable(results / "table", report.columns);
  writeTrialsCsv(results / "trials.csv", scored);
  if (!options.budgets.empty()) {
    for (const BudgetTable& table : report.budgets)
      writeTable(results / "tables" / ("table-" + formatNumber(table.budget_s) + "s"),
                 table.columns);
    writeCurvesCsv(results / "curves.csv", curves);
    for (const char* metric : {"mp", "mape"})
      writeTextAtomic(results / "plots" / ("curves-" + std::string(metric) + ".svg"),
                      curvesSvg(curves, metric));
  }
  return report;
}

ExperimentReport runExperiment(const ExperimentOptions& options, const fs::path& results,
                               const TrialRunner& runner) {
  const std::vector<Trial> trials = planTrials(options);
  std::vector<const Trial*> todo;
  std::size_t mine = 0;  // this shard's trials
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!options.shard.holds(i)) continue;
    ++mine;
    if (!finished(trials[i].folder(results))) todo.push_back(&trials[i]);
  }

  ProgressBar progress("trials", mine, std::cerr);
  progress.skip(mine - todo.size());
  std::vector<std::string> failures;
  std::mutex failures_mutex;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < todo.size();) {
      const Trial& trial = *todo[i];
      const fs::path folder = trial.folder(results);
      std::string note = trial.method + " " + trial.sceneName();
      try {
        const auto lock = TrialLock::tryTake(folder);
        if (!lock) note += " (running elsewhere)";
        if (lock && !finished(folder))  // another process may have finished it since
          buildStaged(folder, [&](const fs::path& partial) {
            runner(trial, partial, options);
            if (!finished(partial)) throw Error(partial, "trial wrote no metrics.json");
            if (!options.keep_frames) dropFrames(partial);
          });
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(failures_mutex);
        failures.push_back(note + ": " + e.what());
        note += " FAILED";
      }
      progress.advance(1, note);
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < std::max(1, options.jobs); ++j) workers.emplace_back(work);
  for (auto& worker : workers) worker.join();
  progress.finish();

  ExperimentReport report = tabulate(options, results);
  report.failures = failures;
  return report;
}

}  // namespace fvp::experiment
