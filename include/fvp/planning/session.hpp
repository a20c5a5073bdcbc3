#pragma once
// The closed loop in simulation under a time budget (DESIGN.md section 1,
// stage 1): an initial view that sees the tag, the target cluster and its
// Attention Region, then plan -> move (simulated robot, timed trajectory) ->
// capture (rendered with wind and noise) -> segment, disparity, integrate,
// until the budget is spent.
//
// Charged to the budget (see budget.hpp): sampling, IG, IK + motion planning
// and map updates (measured, or constants with ComputeTime::Fixed), trajectory
// durations, and a fixed latency per capture, the initial one included. The
// session stops before a move whose trajectory, capture latency and map
// update would overrun the budget, so the budget is exceeded by at most the
// planning compute of that last step.
//
// Output folder: a capture folder (camera_info/, images/left/, disparities/,
// masks/, poses/; images/right/ too with write_right_images), ground_truth.yaml,
// attention.yaml, the map files of fvp/map/map_files.hpp (coarse.bt,
// coarse.ot, fine.ot, roi.ply, map.yaml), run.csv (run_log.hpp),
// planner.yaml (the variant used) and session.yaml (the settings and summary).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/planning/budget.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/planning/robot_setup.hpp>
#include <fvp/planning/run_log.hpp>
#include <fvp/robot/joint_limits.hpp>
#include <fvp/robot/motion_planner.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>
#include <memory>
#include <string>
#include <vector>

namespace fvp {

struct SessionConfig {
  PlannerConfig planner;
  std::filesystem::path output;  // the capture folder to write
  double budget_s = 120.0;
  ComputeTime compute_time = ComputeTime::Measured;
  FixedCosts fixed_costs;
  double capture_latency_s = 1.0;  // charged per capture: settle, flash, transfer
  std::uint64_t seed = 0;          // planner, motion planner, wind and noise

  StereoCamera camera = StereoCamera::fieldDefault();
  sim::RenderOptions render;       // wind and noise on by default
  double initial_distance = 0.35;  // initial view: this far in front of the target cluster
  /// Map integration: every cloud_stride-th pixel of each disparity (the map
  /// is 3 mm at best, so a full-resolution cloud mostly re-hits voxels).
  int cloud_stride = 6;
  bool write_right_images = false;
  /// After the initial view, stereo is matched only inside the image box of
  /// the Attention Region grown by this margin (metres), and only for depths
  /// within the map's integration range (min disparity fx*b/max_range,
  /// rounded down to 16); < 0: whole frames, full range. Leaves in front of
  /// the region still occlude it in the map; what lies elsewhere in the image
  /// enters neither the attention IG nor sizing. SGBM on whole 1440x1080
  /// frames is the slowest part of a session's wall time.
  double disparity_margin = 0.01;

  std::filesystem::path urdf;  // empty: data/robots/ur5_slider.urdf
  /// MoveIt joint_limits.yaml timing every trajectory; empty: the one beside
  /// the URDF (data/robots/joint_limits.yaml, the paper author's UR5 limits).
  std::filesystem::path joint_limits;
  RobotPlacement placement;
  /// A prebuilt workspace tree (robot base frame); null: built at the start
  /// from workspace_samples random configurations at workspace_resolution.
  std::shared_ptr<const WorkspaceTree> workspace;
  std::uint64_t workspace_samples = 400'000;
  double workspace_resolution = 0.04;
  PlanOptions motion;  // OMPL settings; its seed is replaced per attempt

  unsigned threads = 2;  // IG ray casting (0 = all cores)
  /// Called after every step (the initial view included).
  std::function<void(const StepRecord&, const Budget&)> progress;
};

struct RunResult {
  std::vector<StepRecord> steps;  // as in run.csv
  int views = 0;                  // frames captured, the initial one included
  std::size_t candidates = 0;     // candidates evaluated (scored) over the session
  int attempts = 0;               // IK + motion-planning attempts over the session
  double budget_s = 0;
  double budget_used_s = 0;
  double wall_s = 0;  // wall time of the whole session
  /// "budget"; "exhausted" (EDS: sphere used up); "converged" (12 rounds
  /// without a candidate, the last 9 around the Attention Region);
  /// "unreachable" (12 rounds of candidates, none reachable). After 4 idle
  /// rounds the threshold is dropped for the rest of the session
  /// (setRelaxedUtility): the paper plans until the budget is spent, so a
  /// session does not stop just because no view is worth its travel any more.
  std::string stop_reason;
  AttentionRegion attention;
  double initial_unknown_m3 = 0;  // unknown volume in the Attention Region before any scan
  double final_unknown_m3 = 0;
  std::filesystem::path output;
};

/// Runs one session on `scene` and writes its output folder. The folder must
/// not already hold frames. Throws fvp::Error when the robot cannot reach the
/// initial view or no target cluster is found in it.
RunResult runSession(const sim::Scene& scene, const SessionConfig& config);

/// The workspace tree a session builds when none is given (deterministic).
WorkspaceTree buildSessionWorkspace(const RobotModel& model, std::uint64_t samples,
                                    double resolution, std::uint64_t seed = 0);

/// SGBM disparity count for a camera and nearest planned depth: the smallest
/// multiple of 16 covering fx*baseline/min_depth, at least 320 (the reference).
int disparitiesForDepth(const StereoCamera& camera, double min_depth);

}  // namespace fvp
