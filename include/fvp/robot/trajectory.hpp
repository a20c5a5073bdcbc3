#pragma once
// A timed joint trajectory: a piecewise-linear joint path where each segment
// follows a synchronised trapezoidal velocity profile (all joints start and
// stop together, at rest at every waypoint). The robot therefore moves exactly
// along the collision-checked straight segments, and joint velocity and
// acceleration limits hold throughout.

#include <fvp/robot/joints.hpp>
#include <vector>

namespace fvp {

class Trajectory {
 public:
  Trajectory() = default;
  /// Times the path `waypoints` (at least one) under per-joint limits (> 0).
  static Trajectory fromPath(const std::vector<JointVector>& waypoints,
                             const JointVector& max_velocity, const JointVector& max_acceleration);

  bool empty() const { return waypoints_.empty(); }
  /// Total time, seconds (0 for a single waypoint or an empty trajectory).
  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  const std::vector<JointVector>& waypoints() const { return waypoints_; }
  /// Arrival time at each waypoint, seconds; times().front() == 0.
  const std::vector<double>& times() const { return times_; }

  /// Position, velocity and acceleration at time t (clamped to [0, duration]).
  JointVector position(double t) const;
  JointVector velocity(double t) const;
  JointVector acceleration(double t) const;
  /// Positions every `dt` seconds, first and last waypoint included.
  std::vector<JointVector> sample(double dt) const;

 private:
  // Per segment: path parameter s in [0, 1] follows a trapezoid with
  // acceleration a (1/s^2), cruise speed v (1/s), ramp time ta, total time T.
  struct Profile {
    double a = 0.0, v = 0.0, ta = 0.0, total = 0.0;
    double s(double t) const;
    double ds(double t) const;
    double dds(double t) const;
  };
  std::size_t segmentAt(double t) const;
  std::vector<JointVector> waypoints_;
  std::vector<double> times_;
  std::vector<Profile> profiles_;
};

}  // namespace fvp
