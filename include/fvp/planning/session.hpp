#pragma once
// The closed loop under a time budget (docs/design.md#the-closed-loop): a
// first frame that shows the tag gives the target cluster and its Attention
// Region; then plan -> move (a timed joint trajectory) -> capture -> disparity,
// segmentation, integration, until the budget is spent.
//
// The loop runs against two small interfaces, a Camera (fvp/planning/camera.hpp)
// and a Robot (fvp/planning/robot.hpp), so the same Session drives the
// simulator (fvp::runSession in fvp/sim/sim_session.hpp), a real arm in one
// process (runLoop), or a robot stack step by step through files (fvp-step,
// with save/resume).
//
// Charged to the budget (see budget.hpp): sampling, IG, IK + motion planning
// and map updates (measured, or constants with ComputeTime::Fixed), the
// trajectory time the robot reports, and a fixed latency per capture, the
// first one included. A session stops before a move whose trajectory,
// capture latency and map update would overrun the budget, so the budget is
// exceeded by at most the planning compute of that last step.
//
// Output folder: a capture folder (camera_info/, images/left/, disparities/,
// masks/, poses/; images/right/ too with write_right_images), attention.yaml,
// the map files of fvp/map/map_files.hpp (coarse.bt, coarse.ot, fine.ot,
// roi.ply, map.yaml), run.csv (run_log.hpp), planner.yaml (the variant used),
// session.yaml (the settings and summary) and, for the whole-view planner,
// fruitlets.csv (its fruitlet tracks at the end, fruitlet_tracker.hpp).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/planning/budget.hpp>
#include <fvp/planning/camera.hpp>
#include <fvp/planning/candidate.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/planning/robot.hpp>
#include <fvp/planning/run_log.hpp>
#include <fvp/robot/motion_planner.hpp>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

struct SessionConfig {
  PlannerConfig planner;
  std::filesystem::path output;  // the capture folder to write
  double budget_s = 120.0;
  ComputeTime compute_time = ComputeTime::Measured;
  FixedCosts fixed_costs;
  /// Charged per capture: the robot settling, the exposure, image transfer and
  /// the per-view start-up of planning and execution that the budget does not
  /// otherwise see. Calibrated to the paper's images per trial
  /// (docs/design.md#capture-latency).
  double capture_latency_s = 10.5;
  std::uint64_t seed = 0;  // planner, motion planner (and, in simulation, wind and noise)

  StereoCamera camera = StereoCamera::fieldDefault();
  /// Map integration: every cloud_stride-th pixel of each disparity (the map
  /// is 3 mm at best, so a full-resolution cloud mostly re-hits voxels).
  int cloud_stride = 6;
  bool write_right_images = false;
  /// After the first frame, stereo is matched only inside the image box of
  /// the Attention Region grown by this margin (metres), and only for depths
  /// within the map's integration range (min disparity fx*b/max_range,
  /// rounded down to 16); < 0: whole frames, full range. Leaves in front of
  /// the region still occlude it in the map; what lies elsewhere in the image
  /// enters neither the attention IG nor sizing.
  double disparity_margin = 0.01;
  /// The robot writes the frames into the output folder itself (fvp-step):
  /// the session then writes only what it computes, disparities and masks.
  bool frames_in_folder = false;

  std::filesystem::path urdf;  // empty: data/robots/ur5_slider.urdf
  /// MoveIt joint_limits.yaml timing every trajectory; empty: the one beside
  /// the URDF (data/robots/joint_limits.yaml, the paper author's UR5 limits).
  std::filesystem::path joint_limits;
  /// A prebuilt workspace tree (robot base frame); null: built at the start
  /// from workspace_samples random configurations at workspace_resolution.
  std::shared_ptr<const WorkspaceTree> workspace;
  std::uint64_t workspace_samples = 400'000;
  double workspace_resolution = 0.04;
  PlanOptions motion;  // OMPL settings; its seed is replaced per attempt

  unsigned threads = 2;  // IG ray casting (0 = all cores)
  /// Called after every step (the first frame included).
  std::function<void(const StepRecord&, const Budget&)> progress;
};

/// Why a session ended.
enum class StopReason {
  None,         // not over
  Budget,       // the next move would overrun the budget
  Exhausted,    // EDS: its sphere is used up
  Converged,    // 12 rounds without a candidate above the threshold
  Unreachable,  // 12 rounds of candidates, none reachable
};
/// "", "budget", "exhausted", "converged", "unreachable".
const char* toString(StopReason reason);

struct RunResult {
  std::vector<StepRecord> steps;  // as in run.csv
  int views = 0;                  // frames captured, the first one included
  std::size_t candidates = 0;     // candidates evaluated (scored) over the session
  int attempts = 0;               // IK + motion-planning attempts over the session
  double budget_s = 0;
  double budget_used_s = 0;
  double wall_s = 0;  // wall time of the whole session
  /// After 4 idle rounds the threshold is dropped for the rest of the session
  /// (setRelaxedUtility): the paper plans until the budget is spent, so a
  /// session does not stop just because no view is worth its travel any more.
  StopReason stop_reason = StopReason::None;
  AttentionRegion attention;
  double initial_unknown_m3 = 0;  // unknown volume in the Attention Region before any scan
  double final_unknown_m3 = 0;
  std::filesystem::path output;
};

struct SessionState;  // session_state.hpp, private

/// A planned move: the viewpoint chosen and how the robot gets there.
struct Move {
  Candidate candidate;
  Trajectory trajectory;  // from the robot's joints to `goal`
  JointVector goal = JointVector::Zero();
};

class Session {
 public:
  /// `robot`: the arm with its joint limits applied (loadSessionRobot) and
  /// its base pose set. Creates the output folder, which must not hold
  /// frames unless config.frames_in_folder.
  Session(const SessionConfig& config, RobotModel robot);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// The first frame, taken with the robot at `joints`: the target cluster
  /// and its Attention Region are found in it, then it is integrated. Throws
  /// fvp::Error, changing nothing, when it shows no tag or no cluster.
  void begin(CameraFrame frame, const JointVector& joints);
  /// The next move from where the robot is; charges the planning compute.
  /// None when the session is over (stopReason()).
  std::optional<Move> plan();
  /// The frame taken after the robot executed `move` in `trajectory_s`
  /// seconds and stands at `joints`. A frame taken away from the move's pose
  /// is integrated at its own pose.
  void integrate(const Move& move, double trajectory_s, CameraFrame frame,
                 const JointVector& joints);
  /// Writes the map files, run.csv and session.yaml; returns the summary.
  RunResult finish();

  /// Saves the state (map, planner, budget, the planned move) into `folder`,
  /// and resumes from it in another process: the resumed session plans what
  /// this one would have (fvp-step).
  void save(const std::filesystem::path& folder) const;
  static std::unique_ptr<Session> resume(const SessionConfig& config, RobotModel robot,
                                         const std::filesystem::path& folder);

  const RobotModel& robot() const;
  const Budget& budget() const;
  const RunResult& result() const;  // so far
  StopReason stopReason() const;
  /// The move planned last and not yet integrated, if any.
  const std::optional<Move>& pendingMove() const;
  /// Frames integrated so far (the next frame's id).
  int frames() const;

 private:
  explicit Session(std::unique_ptr<SessionState> state);
  std::unique_ptr<SessionState> state_;
};

/// The closed loop after begin(): plan, execute, capture, integrate until the
/// session is over; then finish().
RunResult runLoop(Session& session, Camera& camera, Robot& robot);

/// The robot files of a session: `config`'s, or the defaults when empty
/// (data/robots/ur5_slider.urdf and the joint_limits.yaml beside the URDF).
std::filesystem::path sessionUrdf(const SessionConfig& config);
std::filesystem::path sessionJointLimits(const SessionConfig& config);
/// The robot of a session, timed by its joint limits. Its base pose is the
/// caller's to set.
RobotModel loadSessionRobot(const SessionConfig& config);

/// The workspace tree a session builds when none is given (deterministic).
WorkspaceTree buildSessionWorkspace(const RobotModel& model, std::uint64_t samples,
                                    double resolution, std::uint64_t seed = 0);

/// SGBM disparity count for a camera and nearest planned depth: the smallest
/// multiple of 16 covering fx*baseline/min_depth, at least 320 (the reference).
int disparitiesForDepth(const StereoCamera& camera, double min_depth);

}  // namespace fvp
