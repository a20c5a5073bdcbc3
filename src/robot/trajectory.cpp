#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/robot/trajectory.hpp>

namespace fvp {

double Trajectory::Profile::s(double t) const {
  if (total <= 0.0) return 1.0;
  if (t <= ta) return 0.5 * a * t * t;
  if (t <= total - ta) return 0.5 * a * ta * ta + v * (t - ta);
  const double left = total - t;
  return 1.0 - 0.5 * a * left * left;
}

double Trajectory::Profile::ds(double t) const {
  if (total <= 0.0) return 0.0;
  if (t <= ta) return a * t;
  if (t <= total - ta) return v;
  return a * (total - t);
}

double Trajectory::Profile::dds(double t) const {
  if (total <= 0.0) return 0.0;
  if (t < ta) return a;
  if (t <= total - ta) return 0.0;
  return -a;
}

Trajectory Trajectory::fromPath(const std::vector<JointVector>& waypoints,
                                const JointVector& max_velocity,
                                const JointVector& max_acceleration) {
  if (waypoints.empty()) throw Error("a trajectory needs at least one waypoint");
  if (!(max_velocity.minCoeff() > 0.0) || !(max_acceleration.minCoeff() > 0.0))
    throw Error("trajectory limits must be positive");
  Trajectory trajectory;
  trajectory.waypoints_ = waypoints;
  trajectory.times_.push_back(0.0);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const JointVector delta = (waypoints[i] - waypoints[i - 1]).cwiseAbs();
    Profile profile;
    if (delta.maxCoeff() > 0.0) {
      // Limits on the path parameter s in [0, 1]: the joint that is tightest
      // for its displacement sets them, and all joints move in proportion.
      double speed = INFINITY, accel = INFINITY;
      for (int j = 0; j < kRobotDof; ++j) {
        if (delta[j] <= 0.0) continue;
        speed = std::min(speed, max_velocity[j] / delta[j]);
        accel = std::min(accel, max_acceleration[j] / delta[j]);
      }
      profile.a = accel;
      if (speed * speed / accel >= 1.0) {  // never reaches cruise: triangle
        profile.ta = std::sqrt(1.0 / accel);
        profile.v = accel * profile.ta;
        profile.total = 2.0 * profile.ta;
      } else {
        profile.v = speed;
        profile.ta = speed / accel;
        profile.total = 1.0 / speed + speed / accel;
      }
    }
    trajectory.profiles_.push_back(profile);
    trajectory.times_.push_back(trajectory.times_.back() + profile.total);
  }
  return trajectory;
}

std::size_t Trajectory::segmentAt(double t) const {
  // The segment whose time span holds t (the last one at the end).
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t index = static_cast<std::size_t>(std::distance(times_.begin(), it));
  return std::clamp<std::size_t>(index, 1, profiles_.size()) - 1;
}

JointVector Trajectory::position(double t) const {
  if (waypoints_.empty()) throw Error("empty trajectory");
  if (profiles_.empty()) return waypoints_.front();
  t = std::clamp(t, 0.0, duration());
  const std::size_t k = segmentAt(t);
  const double s = std::clamp(profiles_[k].s(t - times_[k]), 0.0, 1.0);
  return waypoints_[k] + s * (waypoints_[k + 1] - waypoints_[k]);
}

JointVector Trajectory::velocity(double t) const {
  if (profiles_.empty()) return JointVector::Zero();
  t = std::clamp(t, 0.0, duration());
  const std::size_t k = segmentAt(t);
  return profiles_[k].ds(t - times_[k]) * (waypoints_[k + 1] - waypoints_[k]);
}

JointVector Trajectory::acceleration(double t) const {
  if (profiles_.empty()) return JointVector::Zero();
  t = std::clamp(t, 0.0, duration());
  const std::size_t k = segmentAt(t);
  return profiles_[k].dds(t - times_[k]) * (waypoints_[k + 1] - waypoints_[k]);
}

std::vector<JointVector> Trajectory::sample(double dt) const {
  if (!(dt > 0.0)) throw Error("sampling step must be positive");
  std::vector<JointVector> samples;
  if (waypoints_.empty()) return samples;
  const double total = duration();
  const auto steps = static_cast<std::size_t>(std::ceil(total / dt));
  for (std::size_t i = 0; i < steps; ++i) samples.push_back(position(static_cast<double>(i) * dt));
  samples.push_back(waypoints_.back());
  return samples;
}

}  // namespace fvp
