#pragma once
// One Table I trial, start to finish: generate the trial's scene, run the
// planner variant's closed-loop session for the budget, size the capture and
// evaluate it against the scene's ground truth.

#include <filesystem>
#include <fvp/experiment/trial_plan.hpp>
#include <memory>

namespace fvp {
class WorkspaceTree;
}

namespace fvp::experiment {

struct TrialSettings {
  /// Workspace tree shared by every trial (robot base frame); null: each
  /// session builds its own.
  std::shared_ptr<const WorkspaceTree> workspace;
  unsigned threads = 1;  // IG threads per trial (jobs run side by side)
};

/// Runs `trial` into `folder` (empty or absent): the session's capture folder,
/// then centroids/registration/associations/ellipses/sizes tables, sizes.svg
/// and, last, metrics.json. Throws fvp::Error on failure.
void runTrial(const Trial& trial, const std::filesystem::path& folder,
              const ExperimentOptions& options, const TrialSettings& settings);

/// Removes the rasters (images, disparities, masks) of a sized capture
/// folder; its tables, poses, maps and logs are small and stay.
void dropFrames(const std::filesystem::path& folder);

/// The workspace tree shipped in data/robots/workspace.bt.
std::shared_ptr<const WorkspaceTree> defaultWorkspace();

}  // namespace fvp::experiment
