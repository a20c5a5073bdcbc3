#pragma once
// What a Session carries from one step to the next, and how it is saved and
// read back (fvp-step runs one step per process). Private to the planning
// module.

#include <octomap/OcTree.h>

#include <filesystem>
#include <fvp/io/capture_folder.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/planning/frame_perception.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <memory>
#include <optional>

namespace fvp {

struct SessionState {
  SessionState(const SessionConfig& config, RobotModel robot);

  SessionConfig config;
  RobotModel model;
  WorkspaceTree workspace;
  std::unique_ptr<MotionPlanner> motion;  // keeps a reference to `model`
  std::shared_ptr<const octomap::OcTree> environment;
  Budget budget;
  CaptureFolder capture;
  FramePerception perception;
  std::optional<DualMap> map;
  std::optional<ViewpointPlanner> planner;
  FruitletTracker tracker;  // the whole-view planner's fruitlets (fed only for it)

  JointVector joints = JointVector::Zero();  // where the robot is
  std::uint64_t motion_stream = 1000;        // motion-planning seeds: Rng(seed).fork(++stream)
  bool relaxed = false;  // the utility threshold no longer applies (kRelaxAfterRounds)
  int frame_count = 0;
  double last_map_update_s = 0;  // charged for the last scan: the next one's estimate
  std::optional<Move> pending;   // planned, not yet integrated
  StepRecord pending_record;     // its planning charges
  RunResult result;
  Stopwatch wall;
  double earlier_wall_s = 0;  // wall time of the processes before a resume

  void startMap(const AttentionRegion& attention);
  void startPlanner(const Pose& first_view);
  void refreshEnvironment();
  bool tracksFruitlets() const { return config.planner.gain_kind == GainKind::WholeView; }
  /// Feeds a frame's detections to the tracker and records how much of each
  /// fruitlet it saw (after the frame is in the map).
  void trackFruitlets(const CameraFrame& frame);
  WholeViewInputs wholeViewInputs() const;
  /// Completes, integrates and writes a frame; fills the record's map fields.
  void integrate(CameraFrame frame, StepRecord& record);
  void finishStep(StepRecord record);
  std::optional<Move> tryRound(StepRecord& record, int idle_rounds, bool& tried_any);
  std::optional<Move> plan();
};

/// The StopReason that toString names; fvp::Error naming `file` otherwise.
StopReason parseStopReason(const std::string& name, const std::filesystem::path& file);

/// session.yaml: the settings and the summary so far.
void writeSessionYaml(const SessionState& state);

}  // namespace fvp
