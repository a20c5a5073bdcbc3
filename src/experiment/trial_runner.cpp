#include <fvp/experiment/trial_runner.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <fvp/sim/scene.hpp>
#include <fvp/sizing/pipeline.hpp>

namespace fvp::experiment {

std::shared_ptr<const WorkspaceTree> defaultWorkspace() {
  return std::make_shared<WorkspaceTree>(WorkspaceTree::load(findDataFile("robots/workspace.bt")));
}

void runTrial(const Trial& trial, const std::filesystem::path& folder,
              const ExperimentOptions& options, const TrialSettings& settings) {
  const sim::Scene scene = sim::generateScene(sim::parseTopology(trial.topology),
                                              sim::parseFoliage(trial.foliage), trial.scene_seed);
  SessionConfig session;
  session.planner = loadPlannerConfig(findPlannerConfig(trial.method));
  session.output = folder;
  session.budget_s = options.budget_s;
  session.compute_time = parseComputeTime(options.compute_time);
  // The same wind and noise sequence for every variant on a scene.
  session.seed = trial.scene_seed;
  session.workspace = settings.workspace;
  session.threads = settings.threads;
  runSession(scene, session);

  const SizingWorkspace sizing(folder);
  ensureSizes(sizing, SizingOptions{});
  writeEvaluationStep(sizing, readGroundTruth(folder / "ground_truth.yaml"));
}

}  // namespace fvp::experiment
