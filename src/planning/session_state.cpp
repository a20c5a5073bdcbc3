// Saving a session between processes (fvp-step) and its session.yaml.
//
// FOLDER/state.yaml   the budget, the robot's joints, the planner's random
//                     state and EDS tour, the counters, and the planned move
// FOLDER/run.csv      the steps so far
// FOLDER/map/         the map files (fvp/map/map_files.hpp; .ot files are lossless)
//
// Numbers are written so that they read back bit for bit, so a resumed
// session makes the same choices as one that never stopped.
#include "session_state.hpp"

#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/map/map_files.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/robot/joint_limits.hpp>

namespace fvp {
namespace {

namespace fs = std::filesystem;

// Shortest text that reads back as the same double.
YAML::Node exact(double value) { return YAML::Node(formatNumber(value)); }

YAML::Node jointsToYaml(const JointVector& q) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (int i = 0; i < kRobotDof; ++i) node.push_back(exact(q[i]));
  return node;
}

JointVector jointsFromYaml(const YAML::Node& node, const fs::path& file) {
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(kRobotDof))
    throw Error(file, "joints must be a list of " + std::to_string(kRobotDof) + " numbers");
  JointVector q;
  for (int i = 0; i < kRobotDof; ++i) q[i] = node[static_cast<std::size_t>(i)].as<double>();
  return q;
}

YAML::Node tracksToYaml(const std::vector<FruitletTrack>& tracks) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (const FruitletTrack& t : tracks) {
    YAML::Node n;
    n["centre"] = vector3ToYaml(t.sphere.centre);
    n["radius"] = exact(t.sphere.radius);
    n["best_visible"] = exact(t.best_visible);
    n["views"] = t.views;
    for (const MissedView& m : t.missed) {
      YAML::Node miss;
      miss["eye"] = vector3ToYaml(m.eye);
      miss["shortfall"] = exact(m.shortfall);
      n["missed"].push_back(miss);
    }
    node.push_back(n);
  }
  return node;
}

std::vector<FruitletTrack> tracksFromYaml(const YAML::Node& node, const fs::path& file) {
  if (!node.IsSequence()) throw Error(file, "fruitlets must be a list");
  std::vector<FruitletTrack> tracks;
  for (const YAML::Node& n : node) {
    FruitletTrack t;
    t.sphere.centre = requireVector3(n, "centre", file);
    t.sphere.radius = required<double>(n, "radius", file);
    t.best_visible = required<double>(n, "best_visible", file);
    t.views = required<int>(n, "views", file);
    if (!(t.sphere.radius > 0) || !(t.best_visible >= 0 && t.best_visible <= 1) || t.views < 1)
      throw Error(file, "a fruitlet needs radius > 0, best_visible in [0, 1] and views >= 1");
    if (const YAML::Node missed = n["missed"])
      for (const YAML::Node& miss : missed) {
        const MissedView m{requireVector3(miss, "eye", file),
                           required<double>(miss, "shortfall", file)};
        if (!(m.shortfall > 0 && m.shortfall <= 1))
          throw Error(file, "a missed view needs a shortfall in (0, 1]");
        t.missed.push_back(m);
      }
    tracks.push_back(t);
  }
  return tracks;
}

YAML::Node moveToYaml(const Move& move, const StepRecord& record) {
  YAML::Node node;
  const Candidate& c = move.candidate;
  node["pose"] = poseToYaml(c.pose);
  node["target"] = vector3ToYaml(c.target);
  node["sensor_distance"] = exact(c.sensor_distance);
  node["index"] = c.index;
  node["ig"] = exact(c.ig);
  node["cost"] = exact(c.cost);
  node["utility"] = exact(c.utility);
  for (const JointVector& q : move.trajectory.waypoints())
    node["waypoints"].push_back(jointsToYaml(q));
  node["goal"] = jointsToYaml(move.goal);
  YAML::Node r = node["record"];
  r["step"] = record.step;
  r["sampling_s"] = exact(record.sampling_s);
  r["gain_s"] = exact(record.gain_s);
  r["motion_s"] = exact(record.motion_s);
  r["candidates"] = record.candidates;
  r["sampled"] = record.sampled;
  r["targets"] = record.targets;
  r["rounds"] = record.rounds;
  r["attempts"] = record.attempts;
  r["fallback"] = record.fallback;
  return node;
}

void moveFromYaml(const YAML::Node& node, const fs::path& file, const RobotModel& model, Move& move,
                  StepRecord& record) {
  Candidate& c = move.candidate;
  c.pose = poseFromYaml(requireKey(node, "pose", file), file);
  c.target = requireVector3(node, "target", file);
  c.sensor_distance = required<double>(node, "sensor_distance", file);
  c.index = required<int>(node, "index", file);
  c.ig = required<double>(node, "ig", file);
  c.cost = required<double>(node, "cost", file);
  c.utility = required<double>(node, "utility", file);
  std::vector<JointVector> waypoints;
  for (const YAML::Node& q : requireKey(node, "waypoints", file))
    waypoints.push_back(jointsFromYaml(q, file));
  move.trajectory =
      Trajectory::fromPath(waypoints, model.velocityLimits(), model.accelerationLimits());
  move.goal = jointsFromYaml(requireKey(node, "goal", file), file);
  const YAML::Node r = requireKey(node, "record", file);
  record.step = required<int>(r, "step", file);
  record.sampling_s = required<double>(r, "sampling_s", file);
  record.gain_s = required<double>(r, "gain_s", file);
  record.motion_s = required<double>(r, "motion_s", file);
  record.candidates = required<std::size_t>(r, "candidates", file);
  record.sampled = required<std::size_t>(r, "sampled", file);
  record.targets = required<std::size_t>(r, "targets", file);
  record.rounds = required<int>(r, "rounds", file);
  record.attempts = required<int>(r, "attempts", file);
  record.fallback = required<bool>(r, "fallback", file);
}

YAML::Node jointLimitsToYaml(const SessionState& s) {
  YAML::Node node;
  node["file"] = sessionJointLimits(s.config).string();
  for (const RobotJoint& joint : s.model.joints()) {
    node["timed_at"][joint.name]["max_velocity"] = joint.max_velocity;
    node["timed_at"][joint.name]["max_acceleration"] = joint.max_acceleration;
  }
  return node;
}

}  // namespace

void writeSessionYaml(const SessionState& s) {
  const SessionConfig& cfg = s.config;
  const RunResult& r = s.result;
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
  node["robot_base"] = poseToYaml(s.model.basePose());
  node["joint_limits"] = jointLimitsToYaml(s);
  node["views"] = r.views;
  node["candidates"] = r.candidates;
  node["attempts"] = r.attempts;
  node["budget_used_s"] = r.budget_used_s;
  node["wall_s"] = r.wall_s;
  node["stop_reason"] = toString(r.stop_reason);
  node["initial_unknown_m3"] = r.initial_unknown_m3;
  node["final_unknown_m3"] = r.final_unknown_m3;
  writeYamlFile(cfg.output / "session.yaml", node);
}

void Session::save(const fs::path& folder) const {
  const SessionState& s = *state_;
  if (!s.map) throw Error("session: nothing to save before begin()");
  YAML::Node node;
  node["budget_used_s"] = exact(s.budget.used());
  for (int p = 0; p < kPhaseCount; ++p)
    node["budget_phases"][phaseName(static_cast<Phase>(p))] =
        exact(s.budget.perPhase()[static_cast<std::size_t>(p)]);
  node["joints"] = jointsToYaml(s.joints);
  node["motion_stream"] = s.motion_stream;
  node["relaxed"] = s.relaxed;
  node["frames"] = s.frame_count;
  node["last_map_update_s"] = exact(s.last_map_update_s);
  node["views"] = s.result.views;
  node["candidates"] = s.result.candidates;
  node["attempts"] = s.result.attempts;
  node["initial_unknown_m3"] = exact(s.result.initial_unknown_m3);
  node["stop_reason"] = toString(s.result.stop_reason);
  node["wall_s"] = exact(s.wall.seconds() + s.earlier_wall_s);
  const ViewpointPlanner::State planner = s.planner->state();
  for (const std::uint64_t word : planner.rng)
    node["planner"]["rng"].push_back(std::to_string(word));
  node["planner"]["next_even"] = planner.next_even;
  if (planner.tour_start) node["planner"]["tour_start"] = vector3ToYaml(*planner.tour_start);
  if (s.tracksFruitlets()) node["fruitlets"] = tracksToYaml(s.tracker.tracks());
  if (s.pending) node["pending"] = moveToYaml(*s.pending, s.pending_record);
  fs::create_directories(folder);
  writeMapFiles(*s.map, folder / "map");
  writeRunCsv(folder / "run.csv", s.result.steps);
  writeYamlFile(folder / "state.yaml", node);  // last: a complete save has it
}

std::unique_ptr<Session> Session::resume(const SessionConfig& config, RobotModel robot,
                                         const fs::path& folder) {
  const fs::path file = folder / "state.yaml";
  const YAML::Node node = loadYamlFile(file);
  auto s = std::make_unique<SessionState>(config, std::move(robot));
  s->startMap(s->capture.attention());
  s->map.emplace(readMapFiles(folder / "map"));
  s->refreshEnvironment();
  s->startPlanner(s->capture.pose(0));
  ViewpointPlanner::State planner;
  const YAML::Node p = requireKey(node, "planner", file);
  const YAML::Node rng = requireKey(p, "rng", file);
  if (!rng.IsSequence() || rng.size() != planner.rng.size())
    throw Error(file, "planner.rng must hold " + std::to_string(planner.rng.size()) + " words");
  for (std::size_t i = 0; i < planner.rng.size(); ++i)
    planner.rng[i] = std::stoull(rng[i].as<std::string>());
  planner.next_even = required<std::size_t>(p, "next_even", file);
  if (p["tour_start"]) planner.tour_start = requireVector3(p, "tour_start", file);
  s->planner->restore(planner);

  std::array<double, kPhaseCount> phases{};
  for (int i = 0; i < kPhaseCount; ++i)
    phases[static_cast<std::size_t>(i)] = required<double>(requireKey(node, "budget_phases", file),
                                                           phaseName(static_cast<Phase>(i)), file);
  s->budget.restore(required<double>(node, "budget_used_s", file), phases);
  s->joints = jointsFromYaml(requireKey(node, "joints", file), file);
  s->motion_stream = required<std::uint64_t>(node, "motion_stream", file);
  s->relaxed = required<bool>(node, "relaxed", file);
  s->frame_count = required<int>(node, "frames", file);
  s->last_map_update_s = required<double>(node, "last_map_update_s", file);
  s->result.steps = readRunCsv(folder / "run.csv");
  s->result.views = required<int>(node, "views", file);
  s->result.candidates = required<std::size_t>(node, "candidates", file);
  s->result.attempts = required<int>(node, "attempts", file);
  s->result.initial_unknown_m3 = required<double>(node, "initial_unknown_m3", file);
  s->result.stop_reason = parseStopReason(required<std::string>(node, "stop_reason", file), file);
  s->earlier_wall_s = required<double>(node, "wall_s", file);
  if (s->tracksFruitlets())
    s->tracker.setTracks(tracksFromYaml(requireKey(node, "fruitlets", file), file));
  if (node["pending"]) {
    Move move;
    moveFromYaml(node["pending"], file, s->model, move, s->pending_record);
    s->pending = std::move(move);
  }
  return std::unique_ptr<Session>(new Session(std::move(s)));
}

}  // namespace fvp
