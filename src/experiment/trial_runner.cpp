#include <fvp/experiment/budget_prefix.hpp>
#include <fvp/experiment/trial_runner.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <fvp/sim/scene.hpp>
#include <fvp/sim/sim_session.hpp>
#include <fvp/sizing/pipeline.hpp>

namespace fvp::experiment {

std::shared_ptr<const WorkspaceTree> defaultWorkspace() {
  return std::make_shared<WorkspaceTree>(WorkspaceTree::load(findDataFile("robots/workspace.bt")));
}

void dropFrames(const std::filesystem::path& folder) {
  for (const char* stream : {"images", "disparities", "masks"})
    std::filesystem::remove_all(folder / stream);
}

void runTrial(const Trial& trial, const std::filesystem::path& folder,
              const ExperimentOptions& options, const TrialSettings& settings) {
  const sim::Scene scene = sim::generateScene(sim::parseTopology(trial.topology),
                                              sim::parseFoliage(trial.foliage), trial.scene_seed);
  SessionConfig session;
  session.planner = loadPlannerConfig(findPlannerConfig(trial.method));
  session.output = folder;
  session.budget_s = runBudget(options);
  session.compute_time = parseComputeTime(options.compute_time);
  session.joint_limits = options.joint_limits;
  if (options.capture_latency_s) session.capture_latency_s = *options.capture_latency_s;
  // The same wind and noise sequence for every variant on a scene.
  session.seed = trial.scene_seed;
  session.workspace = settings.workspace;
  session.threads = settings.threads;
  runSession(scene, session);

  const GroundTruth truth = readGroundTruth(folder / "ground_truth.yaml");
  const auto sizeAndScore = [&truth](const std::filesystem::path& capture) {
    const SizingWorkspace sizing(capture);
    ensureSizes(sizing, SizingOptions{});
    writeEvaluationStep(sizing, truth);
  };
  for (const double budget : scoredBudgets(options))
    if (budget < session.budget_s) {
      const std::filesystem::path prefix = writeBudgetPrefix(folder, budget);
      sizeAndScore(prefix);
      dropFrames(prefix);  // links to the trial's own frames
    }
  sizeAndScore(folder);  // its metrics.json, written last, marks the trial finished
}

}  // namespace fvp::experiment
