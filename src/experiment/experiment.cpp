#include <atomic>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/progress.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/experiment/staged_folder.hpp>
#include <fvp/experiment/trial_lock.hpp>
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

// The rasters of a finished trial: everything else (tables, poses, maps,
// logs) is small and stays.
void dropFrames(const fs::path& folder) {
  for (const char* stream : {"images", "disparities", "masks"}) fs::remove_all(folder / stream);
}

// Views a trial took: session.yaml's count (fvp-run), else its poses.
int viewsOf(const fs::path& folder) {
  if (fs::exists(folder / "session.yaml"))
    return required<int>(loadYamlFile(folder / "session.yaml"), "views", folder / "session.yaml");
  return static_cast<int>(CaptureFolder::open(folder).frames(Stream::Pose).size());
}

void writeTrialsCsv(const fs::path& file, const std::vector<TrialResult>& trials) {
  CsvTable table({"method", "topology", "foliage", "trial", "scene_seed", "views", "gt", "matched",
                  "sized", "mp", "mae_mm", "mape", "r2"});
  for (const TrialResult& r : trials) {
    const auto number = [](double v) { return std::isfinite(v) ? formatNumber(v) : "nan"; };
    table.addRow({r.trial.method, r.trial.topology, r.trial.foliage, std::to_string(r.trial.index),
                  std::to_string(r.trial.scene_seed), std::to_string(r.views),
                  std::to_string(r.metrics.gt), std::to_string(r.metrics.matched),
                  std::to_string(r.evaluation.sized), number(r.metrics.mp),
                  number(r.metrics.mae_mm), number(r.metrics.mape), number(r.metrics.r2)});
  }
  table.write(file);
}

}  // namespace

TrialResult readTrialResult(const Trial& trial, const fs::path& folder) {
  TrialResult result;
  result.trial = trial;
  result.evaluation =
      evaluateSizes(readSizes(folder / "sizes.csv"), readGroundTruth(folder / "ground_truth.yaml"));
  result.metrics = metricsOf(result.evaluation);
  result.views = viewsOf(folder);
  return result;
}

ExperimentReport tabulate(const ExperimentOptions& options, const fs::path& results) {
  ExperimentReport report;
  for (const Trial& trial : planTrials(options))
    if (finished(trial.folder(results)))
      report.trials.push_back(readTrialResult(trial, trial.folder(results)));
  for (const std::string& method : options.methods) {
    std::vector<Evaluation> evaluations;
    for (const TrialResult& r : report.trials)
      if (r.trial.method == method) evaluations.push_back(r.evaluation);
    const Evaluation pooled = poolEvaluations(evaluations);
    report.columns.push_back({method, metricsOf(pooled), static_cast<int>(evaluations.size())});
    writeTextAtomic(results / "plots" / (method + ".svg"),
                    sizePlotSvg(pooled.matches, method + " vs. simulated sizes"));
  }
  writeTableCsv(results / "table.csv", report.columns);
  writeTextAtomic(results / "table.md", tableMarkdown(report.columns));
  writeTrialsCsv(results / "trials.csv", report.trials);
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
