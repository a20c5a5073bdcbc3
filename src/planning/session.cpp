// The closed-loop session (see session.hpp). The loop itself is runLoop; the
// pieces around it set up the robot, the simulated camera and the output.
#include <algorithm>
#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/map/map_files.hpp>
#include <fvp/perception/point_cloud.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/planning/utility_heap.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <limits>
#include <optional>

#include "collision_environment.hpp"
#include "sim_camera.hpp"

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

void prepareOutput(const std::filesystem::path& output) {
  if (output.empty()) throw Error("session: no output folder");
  if (std::filesystem::exists(output) && !std::filesystem::is_directory(output))
    throw Error(output, "exists and is not a folder");
  if (std::filesystem::exists(output) && !CaptureFolder::open(output).frames().empty())
    throw Error(output, "already holds frames; choose a new folder");
  std::filesystem::create_directories(output);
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

/// The simulated robot. Not movable: the checker and planner keep references
/// to the model.
struct Robot {
  Robot(const sim::Scene& scene, const SessionConfig& cfg);
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  Pose cameraPose() const { return model.cameraPose(q); }

  RobotModel model;
  JointLimits limits;  // as read; the model's joints carry them scaled
  WorkspaceTree workspace;
  std::unique_ptr<MotionPlanner> motion;
  JointVector q = JointVector::Zero();
  std::shared_ptr<const octomap::OcTree> environment;
};

std::filesystem::path urdfOf(const SessionConfig& cfg) {
  return cfg.urdf.empty() ? findDataFile("robots/ur5_slider.urdf") : cfg.urdf;
}

JointLimits jointLimitsOf(const SessionConfig& cfg) {
  return JointLimits::load(cfg.joint_limits.empty() ? jointLimitsBeside(urdfOf(cfg))
                                                    : cfg.joint_limits);
}

Robot::Robot(const sim::Scene& scene, const SessionConfig& cfg)
    : model(RobotModel::load(urdfOf(cfg))), limits(jointLimitsOf(cfg)) {
  limits.applyTo(model);
  const sim::Cluster& cluster = scene.clusters.at(static_cast<std::size_t>(scene.target_cluster));
  model.setBasePose(robotBasePose(model, cluster.center(scene.fruitlets), -Eigen::Vector3d::UnitY(),
                                  cfg.placement));
  workspace = cfg.workspace
                  ? *cfg.workspace
                  : buildSessionWorkspace(model, cfg.workspace_samples, cfg.workspace_resolution);
  workspace.setBasePose(model.basePose());
  CollisionChecker checker(model);
  checker.setGroundPlane(0.0);
  motion = std::make_unique<MotionPlanner>(checker);
}

/// The initial views tried, in order: in front of the target cluster at the
/// configured distance, then farther, then swung sideways and up/down about
/// the cluster (leaves may hide it from straight ahead).
std::vector<Pose> initialViews(const sim::Scene& scene, double distance) {
  const sim::Cluster& cluster = scene.clusters.at(static_cast<std::size_t>(scene.target_cluster));
  const Eigen::Vector3d target = cluster.center(scene.fruitlets);
  std::vector<Pose> views;
  for (double d : {distance, distance + 0.07, distance + 0.14})
    views.push_back(sim::frontalView(scene, d));
  const double kSwing = 0.4;  // radians
  for (double d : {distance, distance + 0.1})
    for (const auto& [yaw, pitch] : std::vector<std::pair<double, double>>{{kSwing, 0},
                                                                           {-kSwing, 0},
                                                                           {0, kSwing},
                                                                           {0, -kSwing},
                                                                           {kSwing, kSwing},
                                                                           {-kSwing, kSwing},
                                                                           {kSwing, -kSwing},
                                                                           {-kSwing, -kSwing}}) {
      const Eigen::Vector3d dir(std::sin(yaw) * std::cos(pitch), -std::cos(yaw) * std::cos(pitch),
                                std::sin(pitch));
      views.push_back(lookAt(target + d * dir, target));
    }
  return views;
}

class Session {
 public:
  Session(const sim::Scene& scene, const SessionConfig& cfg)
      : scene_(scene),
        cfg_(cfg),
        budget_(cfg.budget_s, cfg.compute_time, cfg.fixed_costs),
        robot_(std::make_unique<Robot>(scene, cfg)),
        capture_(CaptureFolder::create(cfg.output, cfg.camera)),
        rng_(cfg.seed) {
    SgbmOptions sgbm;
    sgbm.num_disparities = disparitiesForDepth(cfg.camera, nearestPlannedDepth(cfg.planner) - 0.03);
    camera_.emplace(scene, cfg.camera, cfg.render, sgbm, Rng(cfg.seed).fork(1));
  }

  RunResult run();

 private:
  void initialView();
  bool step();
  /// Integrates a captured frame, writes it and fills the record's map fields.
  void integrate(const SimFrame& frame, StepRecord& record);
  void refreshEnvironment();
  void finish(StepRecord record);
  std::uint64_t nextMotionSeed() { return rng_.fork(++motion_stream_).next(); }

  const sim::Scene& scene_;
  const SessionConfig& cfg_;
  Budget budget_;
  std::unique_ptr<Robot> robot_;
  CaptureFolder capture_;
  Rng rng_;
  std::uint64_t motion_stream_ = 1000;
  std::optional<SimCamera> camera_;
  std::optional<DualMap> map_;
  std::optional<ViewpointPlanner> planner_;
  bool relaxed_ = false;  // the utility threshold no longer applies (kRelaxAfterRounds)
  RunResult result_;
  int frame_ = 0;
  double last_map_update_s_ = 0;
};

void Session::refreshEnvironment() {
  robot_->environment = collisionOctree(*map_);
  robot_->motion->checker().setEnvironment(robot_->environment);
}

void Session::integrate(const SimFrame& frame, StepRecord& record) {
  CloudOptions cloud_options;
  cloud_options.stride = std::max(1, cfg_.cloud_stride);
  cloud_options.max_range = cfg_.planner.map.max_range > 0 ? cfg_.planner.map.max_range : 1e9;
  const Stopwatch cloud_time;
  const FrameCloud cloud =
      cloudFromFrame(frame.disparity, frame.mask, frame.pose, cfg_.camera, cloud_options);
  const double cloud_wall_s = cloud_time.seconds();
  const CpuStopwatch update;
  map_->insert(LabeledCloud{cloud.points, cloud.roi, cloud.origin});
  refreshEnvironment();
  last_map_update_s_ = budget_.cost(Phase::MapUpdate, update.seconds());
  record.map_update_s = budget_.charge(Phase::MapUpdate, update.seconds());

  record.render_wall_s = frame.render_wall_s;
  record.perception_wall_s = frame.perception_wall_s + cloud_wall_s;
  const Stopwatch writing;
  record.frame = frame_;
  capture_.writePose(frame_, frame.pose);
  capture_.writeLeftImage(frame_, frame.left);
  if (cfg_.write_right_images) capture_.writeRightImage(frame_, frame.right);
  capture_.writeDisparity(frame_, frame.disparity);
  capture_.writeMask(frame_, frame.mask);
  record.write_wall_s = writing.seconds();
  ++frame_;
  ++result_.views;
  record.pose = frame.pose;
  record.unknown_m3 = map_->unknownVolumeInAttention();
}

void Session::finish(StepRecord record) {
  record.budget_used_s = budget_.used();
  result_.steps.push_back(record);
  if (cfg_.progress) cfg_.progress(record, budget_);
}

void Session::initialView() {
  // The operator's placement: reaching and trying the initial views is not
  // charged; the first that is reachable and shows the tag and a cluster is used.
  const InverseKinematics ik(robot_->model);
  std::optional<SimFrame> found;
  std::string why = "no initial view is reachable";
  for (const Pose& view : initialViews(scene_, cfg_.initial_distance)) {
    const IkResult r = ik.solve(view, JointVector::Zero(), &robot_->motion->checker());
    if (!r.ok()) continue;
    robot_->q = r.joints;
    SimFrame frame = camera_->capture(robot_->cameraPose());
    try {
      result_.attention =
          extractAttentionRegion(frame.left, frame.disparity, frame.mask, frame.pose, cfg_.camera);
      found = std::move(frame);
      break;
    } catch (const Error& e) {
      why = e.problem();
      writeImage(cfg_.output / "initial_view_failed.png", frame.left);
    }
  }
  if (!found) throw Error("session: initial view: " + why);
  std::filesystem::remove(cfg_.output / "initial_view_failed.png");
  const SimFrame& frame = *found;
  capture_.writeAttention(result_.attention);
  if (cfg_.disparity_margin >= 0) {
    // Disparities of points beyond the integration range are of no use.
    const double range = cfg_.planner.map.max_range > 0 ? cfg_.planner.map.max_range : 1e9;
    const double fb = cfg_.camera.fx() * cfg_.camera.baseline();
    camera_->focusOn(result_.attention, cfg_.disparity_margin,
                     16 * static_cast<int>(std::floor(fb / range / 16.0)));
  }
  map_.emplace(result_.attention, cfg_.planner.map);
  result_.initial_unknown_m3 = map_->unknownVolumeInAttention();
  Eigen::Vector3d side = frame.pose.translation() - result_.attention.center;
  side.z() = 0;
  planner_.emplace(cfg_.planner, result_.attention, side, Rng(cfg_.seed).fork(3).next());

  StepRecord record;
  record.capture_s = budget_.charge(Phase::Capture, cfg_.capture_latency_s);
  integrate(frame, record);
  finish(record);
}

/// One planning step; false when the session is over (result_.stop_reason set).
bool Session::step() {
  StepRecord record;
  record.step = static_cast<int>(result_.steps.size());
  std::optional<Candidate> chosen;
  PlanResult plan;
  int idle_rounds = 0;
  bool tried_any = false;  // some candidate was above the threshold
  while (!chosen) {
    if (budget_.spent()) {
      result_.stop_reason = "budget";
      break;
    }
    const bool fallback = idle_rounds >= kFallbackAfterRounds;
    // Once nothing was worth its travel for a while, informative views are
    // used up for good: from then on the most informative view is taken
    // whatever its cost, so the budget still buys views.
    if (idle_rounds >= kRelaxAfterRounds) relaxed_ = true;
    ProposalRound round = planner_->propose(*map_, cfg_.camera, robot_->cameraPose(),
                                            &robot_->workspace, cfg_.threads, fallback);
    ++record.rounds;
    record.sampling_s += budget_.charge(Phase::Sampling, round.sampling_seconds);
    if (round.exhausted) {
      result_.stop_reason = "exhausted";
      break;
    }
    if (!round.candidates.empty()) record.gain_s += budget_.charge(Phase::Gain, round.gain_seconds);
    record.candidates += round.candidates.size();
    record.sampled += round.sampled;
    record.targets = round.targets;
    record.fallback = round.fallback;
    if (relaxed_)
      for (Candidate& c : round.candidates) setRelaxedUtility(c);
    UtilityHeap heap(std::move(round.candidates));
    const double threshold =
        relaxed_ ? -std::numeric_limits<double>::infinity() : planner_->threshold();
    int attempts = 0;
    while (attempts < cfg_.planner.max_attempts && !budget_.spent()) {
      std::optional<Candidate> candidate = heap.popAbove(threshold);
      if (!candidate) break;
      tried_any = true;
      ++attempts;
      PlanOptions options = cfg_.motion;
      options.seed = nextMotionSeed();
      const CpuStopwatch planning;
      PlanResult attempt = robot_->motion->planToPose(robot_->q, candidate->pose, options);
      record.motion_s += budget_.charge(Phase::Motion, planning.seconds());
      if (attempt.ok()) {
        chosen = std::move(candidate);
        plan = std::move(attempt);
        break;
      }
    }
    record.attempts += attempts;
    planner_->roundFinished(chosen);
    if (!chosen && ++idle_rounds >= kGiveUpAfterRounds) {
      // Nothing worth a move (every utility at or below the threshold), or
      // nothing the robot could reach.
      result_.stop_reason = tried_any ? "unreachable" : "converged";
      break;
    }
  }
  result_.candidates += record.candidates;
  result_.attempts += record.attempts;
  if (!chosen) {
    record.budget_used_s = budget_.used();
    if (record.rounds > 0) finish(record);
    return false;
  }
  // Stop before a move that the budget cannot pay for in full.
  const double move_cost = plan.duration() + cfg_.capture_latency_s + last_map_update_s_;
  if (budget_.used() + move_cost > budget_.total()) {
    result_.stop_reason = "budget";
    record.pose = chosen->pose;  // chosen, not visited
    record.ig = chosen->ig;
    record.utility = chosen->utility;
    finish(record);
    return false;
  }
  record.trajectory_s = budget_.charge(Phase::Trajectory, plan.duration());
  robot_->q = plan.goal;
  record.capture_s = budget_.charge(Phase::Capture, cfg_.capture_latency_s);
  record.ig = chosen->ig;
  record.utility = chosen->utility;
  integrate(camera_->capture(robot_->cameraPose()), record);
  finish(record);
  return true;
}

YAML::Node jointLimitsToYaml(const JointLimits& limits, const RobotModel& model) {
  YAML::Node node;
  node["file"] = limits.source.string();
  node["velocity_scaling"] = limits.velocity_scaling;
  node["acceleration_scaling"] = limits.acceleration_scaling;
  for (int i = 0; i < kRobotDof; ++i) {
    const RobotJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    node["timed_at"][joint.name]["max_velocity"] = joint.max_velocity;
    node["timed_at"][joint.name]["max_acceleration"] = joint.max_acceleration;
  }
  return node;
}

void writeSessionYaml(const SessionConfig& cfg, const RunResult& r, const Robot& robot) {
  YAML::Node node;
  node["planner"] = cfg.planner.name;
  node["seed"] = cfg.seed;
  node["budget_s"] = cfg.budget_s;
  node["compute_time"] = computeTimeName(cfg.compute_time);
  node["capture_latency_s"] = cfg.capture_latency_s;
  node["cloud_stride"] = cfg.cloud_stride;
  node["disparity_margin"] = cfg.disparity_margin;
  node["image_width"] = cfg.camera.width();
  node["image_height"] = cfg.camera.height();
  node["robot_base"] = poseToYaml(robot.model.basePose());
  node["joint_limits"] = jointLimitsToYaml(robot.limits, robot.model);
  node["views"] = r.views;
  node["candidates"] = r.candidates;
  node["attempts"] = r.attempts;
  node["budget_used_s"] = r.budget_used_s;
  node["wall_s"] = r.wall_s;
  node["stop_reason"] = r.stop_reason;
  node["initial_unknown_m3"] = r.initial_unknown_m3;
  node["final_unknown_m3"] = r.final_unknown_m3;
  writeYamlFile(cfg.output / "session.yaml", node);
}

RunResult Session::run() {
  const Stopwatch wall;
  writeGroundTruth(capture_.file("ground_truth.yaml"), sim::groundTruth(scene_));
  writeTextAtomic(capture_.file("planner.yaml"), plannerConfigToYaml(cfg_.planner));
  initialView();
  while (step()) {
  }
  if (result_.stop_reason.empty()) result_.stop_reason = "budget";
  result_.budget_s = budget_.total();
  result_.budget_used_s = budget_.used();
  result_.final_unknown_m3 = map_->unknownVolumeInAttention();
  result_.output = cfg_.output;
  writeMapFiles(*map_, cfg_.output);
  writeRunCsv(capture_.file("run.csv"), result_.steps);
  result_.wall_s = wall.seconds();
  writeSessionYaml(cfg_, result_, *robot_);
  return result_;
}

}  // namespace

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

RunResult runSession(const sim::Scene& scene, const SessionConfig& config) {
  if (scene.clusters.empty()) throw Error("session: the scene has no clusters");
  prepareOutput(config.output);
  Session session(scene, config);
  return session.run();
}

}  // namespace fvp
