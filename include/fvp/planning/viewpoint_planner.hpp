#pragma once
// One planner variant's proposals: each round samples candidates (ROI
// frontier targets and Fibonacci caps for FVP, Zaenker's random ROI sampling
// for RVP, a partial sphere around the Attention Region for RS and EDS),
// drops those outside the workspace tree, and scores them (IG, cost,
// utility). The caller pushes a round into a UtilityHeap and tries the
// candidates in order with IK and motion planning (runSession does).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/planning/candidate.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <fvp/planning/planner_config.hpp>
#include <optional>
#include <vector>

namespace fvp {

class WorkspaceTree;

/// What the whole-view planner (information_gain: whole_view) scores with
/// beside the map: the fruitlets tracked so far, and the estimated seconds
/// to reach a camera pose and capture there. Without them (fvp-plan on
/// files) it has no fruitlets and every view costs one second.
struct WholeViewInputs {
  std::vector<FruitletTrack> tracks;
  std::function<double(const Pose&)> seconds;
};

struct ProposalRound {
  std::vector<Candidate> candidates;  // in the workspace, scored
  std::size_t sampled = 0;            // before the workspace filter
  std::size_t targets = 0;            // ROI frontier targets found (ROI samplers)
  bool fallback = false;              // sampled around the Attention Region: no frontier
  bool exhausted = false;             // EDS: every viewpoint of its sphere has been tried
  double sampling_seconds = 0;        // CPU time: frontiers, sampling, workspace filter
  double gain_seconds = 0;            // CPU time: IG and utility
};

class ViewpointPlanner {
 public:
  /// `robot_side`: direction from the scene toward the robot; every partial
  /// sphere is centred on it (made unit here; must not be zero).
  ViewpointPlanner(PlannerConfig config, const AttentionRegion& attention,
                   const Eigen::Vector3d& robot_side, std::uint64_t seed);

  /// One sampling round at the current camera pose. `workspace` may be null
  /// (no filter). `fallback` forces sampling around the Attention Region for
  /// the ROI samplers (as when no ROI frontier exists). IG rays are cast on
  /// `threads` threads (0 = all cores). `whole` is read by the whole-view
  /// planner only.
  ProposalRound propose(const DualMap& map, const StereoCamera& camera, const Pose& current,
                        const WorkspaceTree* workspace, unsigned threads = 1, bool fallback = false,
                        const WholeViewInputs& whole = {});

  /// Tells the planner how a round ended: the executed candidate, or none when
  /// every candidate tried failed (EDS then moves past them all).
  void roundFinished(const std::optional<Candidate>& executed);

  /// Utility threshold in effect: the config's for IG variants, -infinity for
  /// RS and EDS (every candidate is tried, in sampling order).
  double threshold() const;

  /// What the planner has drawn and visited so far, to go on with it in
  /// another process (fvp-step): a planner restored to a state proposes what
  /// the saved one would have.
  struct State {
    Rng::State rng{};
    std::size_t next_even = 0;
    std::optional<Eigen::Vector3d> tour_start;  // EDS: where its tour was planned from
  };
  State state() const { return {rng_.state(), next_even_, tour_start_}; }
  void restore(const State& state);

  const PlannerConfig& config() const { return config_; }
  const Eigen::Vector3d& robotSide() const { return robot_side_; }

 private:
  std::vector<Candidate> sample(const DualMap& map, ProposalRound& round, bool fallback,
                                const WholeViewInputs& whole);
  void score(const DualMap& map, const StereoCamera& camera, const Pose& current, unsigned threads,
             const WholeViewInputs& whole, std::vector<Candidate>& candidates) const;

  /// fvp-whole: a Fibonacci cap around every fruitlet not yet seen whole.
  void addFruitletViews(const WholeViewInputs& whole, std::vector<Candidate>& candidates);
  void scoreWholeView(const DualMap& map, const StereoCamera& camera, const WholeViewInputs& whole,
                      std::vector<Candidate>& candidates) const;

  /// EDS visits its sphere in the shortest open tour from the first pose it
  /// plans from (fvp/planning/tour.hpp), not in spiral order.
  void orderEvenSphere(const Eigen::Vector3d& start);

  PlannerConfig config_;
  AttentionRegion attention_;
  Eigen::Vector3d robot_side_;
  Rng rng_;
  std::vector<Candidate> even_sphere_;         // EDS sequence
  std::size_t next_even_ = 0;                  // EDS: next index to visit
  std::optional<Eigen::Vector3d> tour_start_;  // EDS: set once the sequence is in tour order
};

}  // namespace fvp

#include <filesystem>

namespace fvp {

/// The candidates in the order the planner tries them (UtilityHeap order:
/// utility descending, then sampling order).
std::vector<Candidate> rankCandidates(std::vector<Candidate> candidates);

/// viewpoints.csv, one ranked candidate a row:
/// rank,x,y,z,qw,qx,qy,qz,target_x,target_y,target_z,distance,ig,cost,utility
/// (camera-to-world pose of the left optical frame; ig NaN for RS/EDS).
void writeViewpointsCsv(const std::filesystem::path& file, const std::vector<Candidate>& ranked);

/// The direction from the scene toward the robot for a planning step on
/// files: the horizontal part of the tag's face normal when the region has a
/// tag pose (the tag faces the robot), else of the direction from the region
/// centre to the camera.
Eigen::Vector3d robotSideOf(const AttentionRegion& attention, const Pose& camera);

}  // namespace fvp
