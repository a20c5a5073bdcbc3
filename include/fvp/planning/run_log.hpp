#pragma once
// run.csv of a session: one row per step (the initial view is step 0), the
// seconds charged to each phase, the chosen pose, its IG, utility and
// (fvp-whole) whole-view gain, how many candidates were evaluated, and the
// unknown volume inside the Attention Region after the step's scan was
// integrated.

#include <cstddef>
#include <filesystem>
#include <fvp/core/pose.hpp>
#include <fvp/planning/candidate.hpp>
#include <limits>
#include <string>
#include <vector>

namespace fvp {

struct StepRecord {
  int step = 0;
  int frame = -1;  // capture frame id (-1: nothing captured)
  // Seconds charged to the budget in this step, per phase.
  double sampling_s = 0, gain_s = 0, motion_s = 0, map_update_s = 0;
  double trajectory_s = 0, capture_s = 0;
  double budget_used_s = 0;      // cumulative, after this step
  Pose pose = Pose::Identity();  // camera pose captured from
  double ig = std::numeric_limits<double>::quiet_NaN();
  double utility = std::numeric_limits<double>::quiet_NaN();
  double whole_gain = std::numeric_limits<double>::quiet_NaN();  // fvp-whole's gain of the view
  std::size_t candidates = 0;  // scored (in the workspace), over every round of the step
  std::size_t sampled = 0;     // sampled before the workspace filter
  std::size_t targets = 0;     // ROI frontier targets in the last round
  int rounds = 0;              // sampling rounds (resampling after an exhausted heap)
  int attempts = 0;            // IK + motion-planning attempts
  bool fallback = false;       // last round sampled around the Attention Region
  double unknown_m3 = std::numeric_limits<double>::quiet_NaN();  // after integration
  // Wall time of the simulated camera, not charged: rendering, then SGBM +
  // segmentation + point cloud, then writing the frame's files.
  double render_wall_s = 0, perception_wall_s = 0, write_wall_s = 0;

  /// Records the scores of the view the step moves to.
  void setChosen(const Candidate& c) {
    ig = c.ig;
    utility = c.utility;
    whole_gain = c.whole_gain;
  }

  double chargedSeconds() const {
    return sampling_s + gain_s + motion_s + map_update_s + trajectory_s + capture_s;
  }
};

/// The header of run.csv, in column order.
const std::vector<std::string>& runCsvHeader();
/// Writes run.csv atomically.
void writeRunCsv(const std::filesystem::path& file, const std::vector<StepRecord>& steps);
/// Reads it back (poses, phases and counts), fvp::Error on bad content.
std::vector<StepRecord> readRunCsv(const std::filesystem::path& file);

}  // namespace fvp
