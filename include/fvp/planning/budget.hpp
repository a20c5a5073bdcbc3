#pragma once
// The time budget of a session (docs/design.md#time-budget): planner
// compute (sampling, IG, IK + motion planning, map update) as measured, plus
// the simulated trajectory durations, plus a fixed latency per capture.
// Rendering and the simulated camera pipeline are not charged.
//
// Compute is measured as the process's CPU time (CpuStopwatch), not wall
// time: a session then costs the same whether it runs alone or beside other
// trials and builds, and equals the wall time of a one-core machine.
// With ComputeTime::Fixed every compute phase charges a constant instead, so
// that the same seed gives the same run (tests).

#include <array>
#include <chrono>
#include <string>

namespace fvp {

enum class Phase { Sampling, Gain, Motion, MapUpdate, Trajectory, Capture };
constexpr int kPhaseCount = 6;
/// "sampling", "gain", "motion", "map_update", "trajectory", "capture".
const char* phaseName(Phase phase);
/// Compute phases are the ones ComputeTime::Fixed replaces by constants.
bool isComputePhase(Phase phase);

enum class ComputeTime { Measured, Fixed };
/// "measured" / "fixed"; fvp::Error otherwise.
ComputeTime parseComputeTime(const std::string& name);
const char* computeTimeName(ComputeTime mode);

/// What ComputeTime::Fixed charges for one occurrence of each compute phase.
struct FixedCosts {
  double sampling = 0.05;   // one sampling round (frontiers + candidates + workspace filter)
  double gain = 0.5;        // scoring one round of candidates
  double motion = 0.3;      // one IK + motion-planning attempt
  double map_update = 0.2;  // integrating one scan
};

class Budget {
 public:
  Budget(double total_seconds, ComputeTime mode, const FixedCosts& fixed = {});

  /// Charges one occurrence of `phase` that took `measured_seconds` of CPU
  /// time (or, for Trajectory and Capture, lasts that long) and returns the
  /// seconds charged.
  double charge(Phase phase, double measured_seconds);
  /// Every phase's charge so far, and their total as accumulated.
  const std::array<double, kPhaseCount>& perPhase() const { return per_phase_; }
  /// Restores a budget saved by another process (fvp-step): the total as
  /// it was accumulated, and each phase's share.
  void restore(double used, const std::array<double, kPhaseCount>& per_phase) {
    used_ = used;
    per_phase_ = per_phase;
  }
  /// What charging `phase` with `measured_seconds` would cost, without charging.
  double cost(Phase phase, double measured_seconds) const;

  double total() const { return total_; }
  double used() const { return used_; }
  double remaining() const { return total_ - used_; }
  bool spent() const { return used_ >= total_; }
  /// Seconds charged to one phase so far.
  double used(Phase phase) const { return per_phase_[static_cast<int>(phase)]; }
  ComputeTime mode() const { return mode_; }

 private:
  double total_;
  ComputeTime mode_;
  FixedCosts fixed_;
  double used_ = 0;
  std::array<double, kPhaseCount> per_phase_{};
};

/// Wall time since construction, seconds (steady clock).
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// CPU time of the whole process (all its threads) since construction, seconds.
class CpuStopwatch {
 public:
  CpuStopwatch() : start_(now()) {}
  double seconds() const { return now() - start_; }

 private:
  static double now();
  double start_;
};

}  // namespace fvp
