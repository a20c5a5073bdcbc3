// The closed-loop session (see session.hpp): begin on the first frame, then
// plan() and integrate() in turn. State holds everything a session carries
// from one step to the next, which is what save() writes (session_state.cpp).
#include <algorithm>
#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/map/map_files.hpp>
#include <fvp/perception/point_cloud.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <fvp/planning/frame_perception.hpp>
#include <fvp/planning/move_time.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/planning/utility_heap.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/joint_limits.hpp>
#include <limits>

#include "collision_environment.hpp"
#include "session_state.hpp"

namespace fvp {
namespace {

/// Consecutive rounds without an executed move after which the ROI samplers
/// sample around the Attention Region instead, and after which a session
/// gives up (nothing reachable).
constexpr int kFallbackAfterRounds = 3;
constexpr int kGiveUpAfterRounds = 12;
/// Idle rounds after which the utility threshold no longer applies, for the
/// rest of the session.
constexpr int kRelaxAfterRounds = 4;

/// The output capture folder: new, or the robot's own with frames_in_folder.
CaptureFolder openOutput(const SessionConfig& config) {
  const std::filesystem::path& output = config.output;
  if (output.empty()) throw Error("session: no output folder");
  if (std::filesystem::exists(output) && !std::filesystem::is_directory(output))
    throw Error(output, "exists and is not a folder");
  if (!config.frames_in_folder && std::filesystem::exists(output) &&
      !CaptureFolder::open(output).frames().empty())
    throw Error(output, "already holds frames; choose a new folder");
  if (config.frames_in_folder) return CaptureFolder::open(output);
  std::filesystem::create_directories(output);
  return CaptureFolder::create(output, config.camera);
}

/// The nearest depth a variant plans to see the target from.
double nearestPlannedDepth(const PlannerConfig& p) {
  const SamplingConfig& s = p.sampling;
  switch (p.sampler) {
    case SamplerKind::RoiFibonacci:
      return s.sensor_distance;
    case SamplerKind::RoiRandom:
      return s.min_distance;
    default:
      return s.sphere_distance;
  }
}

SgbmOptions sessionSgbm(const SessionConfig& config) {
  SgbmOptions sgbm;
  sgbm.num_disparities =
      disparitiesForDepth(config.camera, nearestPlannedDepth(config.planner) - 0.03);
  return sgbm;
}

}  // namespace

StopReason parseStopReason(const std::string& name, const std::filesystem::path& file) {
  for (const StopReason r : {StopReason::None, StopReason::Budget, StopReason::Exhausted,
                             StopReason::Converged, StopReason::Unreachable})
    if (name == toString(r)) return r;
  throw Error(file, "unknown stop reason '" + name + "'");
}

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::None:
      return "";
    case StopReason::Budget:
      return "budget";
    case StopReason::Exhausted:
      return "exhausted";
    case StopReason::Converged:
      return "converged";
    case StopReason::Unreachable:
      return "unreachable";
  }
  return "";
}

SessionState::SessionState(const SessionConfig& cfg, RobotModel robot)
    : config(cfg),
      model(std::move(robot)),
      budget(cfg.budget_s, cfg.compute_time, cfg.fixed_costs),
      capture(openOutput(cfg)),
      perception(cfg.camera, sessionSgbm(cfg)) {
  workspace = cfg.workspace
                  ? *cfg.workspace
                  : buildSessionWorkspace(model, cfg.workspace_samples, cfg.workspace_resolution);
  workspace.setBasePose(model.basePose());
  CollisionChecker checker(model);
  checker.setGroundPlane(0.0);
  motion = std::make_unique<MotionPlanner>(checker);
  result.output = cfg.output;
  result.budget_s = cfg.budget_s;
}

void SessionState::startMap(const AttentionRegion& attention) {
  result.attention = attention;
  if (config.disparity_margin >= 0) {
    // Disparities of points beyond the integration range are of no use.
    const double fb = config.camera.fx() * config.camera.baseline();
    perception.focusOn(
        attention, config.disparity_margin,
        16 * static_cast<int>(std::floor(fb / config.planner.map.rangeLimit() / 16.0)));
  }
  map.emplace(attention, config.planner.map);
}

void SessionState::startPlanner(const Pose& first_view) {
  Eigen::Vector3d side = first_view.translation() - result.attention.center;
  side.z() = 0;
  planner.emplace(config.planner, result.attention, side, Rng(config.seed).fork(3).next());
}

void SessionState::refreshEnvironment() {
  environment = collisionOctree(*map);
  motion->checker().setEnvironment(environment);
}

void SessionState::integrate(CameraFrame frame, StepRecord& record) {
  const bool had_disparity = !frame.disparity.empty(), had_mask = !frame.mask.empty();
  record.perception_wall_s = perception.complete(frame);
  CloudOptions cloud_options;
  cloud_options.stride = std::max(1, config.cloud_stride);
  cloud_options.max_range = config.planner.map.rangeLimit();
  const Stopwatch cloud_time;
  const LabeledCloud cloud =
      cloudFromFrame(frame.disparity, frame.mask, frame.pose, config.camera, cloud_options);
  record.perception_wall_s += cloud_time.seconds();
  const CpuStopwatch update;
  map->insert(cloud);
  refreshEnvironment();
  if (tracksFruitlets()) trackFruitlets(frame);
  last_map_update_s = budget.cost(Phase::MapUpdate, update.seconds());
  record.map_update_s = budget.charge(Phase::MapUpdate, update.seconds());

  record.render_wall_s = frame.capture_wall_s;
  const Stopwatch writing;
  record.frame = frame_count;
  if (!config.frames_in_folder) {
    capture.writePose(frame_count, frame.pose);
    capture.writeLeftImage(frame_count, frame.left);
    if (config.write_right_images && !frame.right.empty())
      capture.writeRightImage(frame_count, frame.right);
  }
  if (!config.frames_in_folder || !had_disparity)
    capture.writeDisparity(frame_count, frame.disparity);
  if (!config.frames_in_folder || !had_mask) capture.writeMask(frame_count, frame.mask);
  record.write_wall_s = writing.seconds();
  ++frame_count;
  ++result.views;
  record.pose = frame.pose;
  record.unknown_m3 = map->unknownVolumeInAttention();
}

void SessionState::trackFruitlets(const CameraFrame& frame) {
  const std::vector<TrackedDetection> detections =
      tracker.addFrame(frame.disparity, frame.mask, frame.pose, config.camera, result.attention);
  const WholeViewConfig& whole = config.planner.whole_view;
  // What the map, this frame's scan included, predicts each track shows;
  // computed once a track, on first use.
  std::vector<double> promised(tracker.tracks().size(), -1.0);
  auto predicted = [&](std::size_t i) {
    if (promised[i] < 0)
      promised[i] = visibleFraction(*map, config.camera, frame.pose, tracker.tracks()[i].sphere,
                                    whole.visibility);
    return promised[i];
  };
  std::vector<double> seen(tracker.tracks().size(), 0.0);
  std::vector<bool> born(tracker.tracks().size(), false);  // started by this frame
  for (const TrackedDetection& d : detections) {
    const std::size_t i = static_cast<std::size_t>(d.track);
    // The mask tells what the camera saw of it, the map what stood in front
    // (a first partial view sets the radius itself, so its mask looks whole).
    seen[i] = maskCoverage(d.pixels, d.depth, tracker.tracks()[i].sphere.radius, config.camera);
    tracker.observe(i, std::min(seen[i], predicted(i)));
    born[i] = tracker.tracks()[i].views == 1;
  }
  if (!(whole.missed_view_spread > 0)) return;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!born[i]) tracker.compare(i, frame.pose.translation(), predicted(i), seen[i]);
}

WholeViewInputs SessionState::wholeViewInputs() const {
  if (!tracksFruitlets()) return {};
  const InverseKinematics& ik = motion->ik();
  const JointVector from = joints;
  const double latency = config.capture_latency_s;
  return {tracker.tracks(), [&ik, from, latency](const Pose& pose) {
            return estimatedMoveSeconds(ik, from, pose) + latency;
          }};
}

void SessionState::finishStep(StepRecord record) {
  record.budget_used_s = budget.used();
  result.steps.push_back(record);
  if (config.progress) config.progress(record, budget);
}

/// Samples and scores one round, then tries its candidates best first with
/// IK and motion planning; the move found, if any.
std::optional<Move> SessionState::tryRound(StepRecord& record, int idle_rounds, bool& tried_any) {
  // Once nothing was worth its travel for a while, informative views are
  // used up for good: from then on the most informative view is taken
  // whatever its cost, so the budget still buys views.
  if (idle_rounds >= kRelaxAfterRounds) relaxed = true;
  const Pose current = model.cameraPose(joints);
  ProposalRound round = planner->propose(*map, config.camera, current, &workspace, config.threads,
                                         idle_rounds >= kFallbackAfterRounds, wholeViewInputs());
  ++record.rounds;
  record.sampling_s += budget.charge(Phase::Sampling, round.sampling_seconds);
  if (round.exhausted) {
    result.stop_reason = StopReason::Exhausted;
    return std::nullopt;
  }
  if (!round.candidates.empty()) record.gain_s += budget.charge(Phase::Gain, round.gain_seconds);
  record.candidates += round.candidates.size();
  record.sampled += round.sampled;
  record.targets = round.targets;
  record.fallback = round.fallback;
  // The whole-view utility already prefers what is left to see; relaxing
  // only drops its threshold.
  if (relaxed && !tracksFruitlets())
    for (Candidate& c : round.candidates) setRelaxedUtility(c);
  UtilityHeap heap(std::move(round.candidates));
  const double threshold =
      relaxed ? -std::numeric_limits<double>::infinity() : planner->threshold();
  std::optional<Move> move;
  for (int attempts = 0; attempts < config.planner.max_attempts && !budget.spent();) {
    std::optional<Candidate> candidate = heap.popAbove(threshold);
    if (!candidate) break;
    tried_any = true;
    ++attempts;
    ++record.attempts;
    PlanOptions options = config.motion;
    options.seed = Rng(config.seed).fork(++motion_stream).next();
    const CpuStopwatch planning;
    PlanResult attempt = motion->planToPose(joints, candidate->pose, options);
    record.motion_s += budget.charge(Phase::Motion, planning.seconds());
    if (attempt.ok()) {
      move = Move{std::move(*candidate), std::move(attempt.trajectory), attempt.goal};
      break;
    }
  }
  planner->roundFinished(move ? std::optional<Candidate>(move->candidate) : std::nullopt);
  return move;
}

std::optional<Move> SessionState::plan() {
  if (result.stop_reason != StopReason::None) return std::nullopt;
  StepRecord record;
  record.step = static_cast<int>(result.steps.size());
  std::optional<Move> move;
  bool tried_any = false;  // some candidate was above the threshold
  for (int idle_rounds = 0; !move && result.stop_reason == StopReason::None;) {
    if (budget.spent()) {
      result.stop_reason = StopReason::Budget;
    } else if (!(move = tryRound(record, idle_rounds, tried_any)) &&
               result.stop_reason == StopReason::None && ++idle_rounds >= kGiveUpAfterRounds) {
      // Nothing worth a move (every utility at or below the threshold), or
      // nothing the robot could reach.
      result.stop_reason = tried_any ? StopReason::Unreachable : StopReason::Converged;
    }
  }
  result.candidates += record.candidates;
  result.attempts += record.attempts;
  if (!move) {
    if (record.rounds > 0) finishStep(record);
    return std::nullopt;
  }
  record.setChosen(move->candidate);
  // Stop before a move that the budget cannot pay for in full.
  const double move_cost =
      move->trajectory.duration() + config.capture_latency_s + last_map_update_s;
  if (budget.used() + move_cost > budget.total()) {
    result.stop_reason = StopReason::Budget;
    record.pose = move->candidate.pose;  // chosen, not visited
    finishStep(record);
    return std::nullopt;
  }
  pending = move;
  pending_record = record;
  return move;
}

Session::Session(const SessionConfig& config, RobotModel robot)
    : state_(std::make_unique<SessionState>(config, std::move(robot))) {}
Session::Session(std::unique_ptr<SessionState> state) : state_(std::move(state)) {}
Session::~Session() = default;

void Session::begin(CameraFrame frame, const JointVector& joints) {
  SessionState& s = *state_;
  if (s.map) throw Error("session: begin() called twice");
  // Found before anything is written, so a frame without a target changes nothing.
  s.perception.complete(frame);
  const AttentionRegion attention =
      extractAttentionRegion(frame.left, frame.disparity, frame.mask, frame.pose, s.config.camera);
  s.capture.writeAttention(attention);
  writeTextAtomic(s.capture.file("planner.yaml"), plannerConfigToYaml(s.config.planner));
  s.startMap(attention);
  s.result.initial_unknown_m3 = s.map->unknownVolumeInAttention();
  s.startPlanner(frame.pose);
  s.joints = joints;
  StepRecord record;
  record.capture_s = s.budget.charge(Phase::Capture, s.config.capture_latency_s);
  s.integrate(std::move(frame), record);
  s.finishStep(record);
}

std::optional<Move> Session::plan() {
  if (!state_->map) throw Error("session: plan() before begin()");
  if (state_->pending) throw Error("session: the planned move has not been integrated");
  return state_->plan();
}

void Session::integrate(const Move& move, double trajectory_s, CameraFrame frame,
                        const JointVector& joints) {
  SessionState& s = *state_;
  if (!s.pending) throw Error("session: integrate() without a planned move");
  StepRecord record = s.pending_record;
  s.pending.reset();
  record.trajectory_s = s.budget.charge(Phase::Trajectory, trajectory_s);
  record.capture_s = s.budget.charge(Phase::Capture, s.config.capture_latency_s);
  record.setChosen(move.candidate);
  s.joints = joints;
  s.integrate(std::move(frame), record);
  s.finishStep(record);
}

RunResult Session::finish() {
  SessionState& s = *state_;
  RunResult& r = s.result;
  if (r.stop_reason == StopReason::None) r.stop_reason = StopReason::Budget;
  r.budget_used_s = s.budget.used();
  if (s.map) {
    r.final_unknown_m3 = s.map->unknownVolumeInAttention();
    writeMapFiles(*s.map, s.config.output);
  }
  writeRunCsv(s.capture.file("run.csv"), r.steps);
  if (s.tracksFruitlets()) writeFruitletsCsv(s.capture.file("fruitlets.csv"), s.tracker.tracks());
  r.wall_s = s.wall.seconds() + s.earlier_wall_s;
  writeSessionYaml(s);
  return r;
}

const RobotModel& Session::robot() const { return state_->model; }
const Budget& Session::budget() const { return state_->budget; }
const RunResult& Session::result() const { return state_->result; }
StopReason Session::stopReason() const { return state_->result.stop_reason; }
const std::optional<Move>& Session::pendingMove() const { return state_->pending; }
int Session::frames() const { return state_->frame_count; }

RunResult runLoop(Session& session, Camera& camera, Robot& robot) {
  while (const std::optional<Move> move = session.plan()) {
    const double seconds = robot.execute(move->trajectory);
    const JointVector joints = robot.joints();
    session.integrate(*move, seconds, camera.capture(session.robot().cameraPose(joints)), joints);
  }
  return session.finish();
}

std::filesystem::path sessionUrdf(const SessionConfig& config) {
  return config.urdf.empty() ? findDataFile("robots/ur5_slider.urdf") : config.urdf;
}

std::filesystem::path sessionJointLimits(const SessionConfig& config) {
  return config.joint_limits.empty() ? jointLimitsBeside(sessionUrdf(config)) : config.joint_limits;
}

RobotModel loadSessionRobot(const SessionConfig& config) {
  RobotModel model = RobotModel::load(sessionUrdf(config));
  JointLimits::load(sessionJointLimits(config)).applyTo(model);
  return model;
}

int disparitiesForDepth(const StereoCamera& camera, double min_depth) {
  const double fb = camera.fx() * camera.baseline();
  auto multiple16 = [](double d) { return 16 * static_cast<int>(std::ceil(d / 16.0 - 1e-9)); };
  // The reference 320 disparities of the field camera (fx*b = 104.4 px m), scaled.
  const int reference = multiple16(320.0 * fb / 104.4);
  const int needed = min_depth > 0 ? multiple16(fb / min_depth) : reference;
  return std::max({16, reference, needed});
}

WorkspaceTree buildSessionWorkspace(const RobotModel& model, std::uint64_t samples,
                                    double resolution, std::uint64_t seed) {
  WorkspaceOptions options;
  options.samples = samples;
  options.resolution = resolution;
  options.seed = seed;
  options.threads = 0;
  return WorkspaceTree::build(model, options);
}

}  // namespace fvp
