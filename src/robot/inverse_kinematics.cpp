#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>

namespace fvp {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// The 2*pi-equivalent of `angle` within [lower, upper] nearest to `near`;
// false if there is none.
bool nearestEquivalent(double angle, double near, double lower, double upper, double& out) {
  // Start at the equivalent nearest `near`, then step towards the range.
  double best = angle + kTwoPi * std::round((near - angle) / kTwoPi);
  bool found = false;
  for (int k = -2; k <= 2; ++k) {
    const double candidate = best + k * kTwoPi;
    if (candidate < lower - 1e-12 || candidate > upper + 1e-12) continue;
    if (!found || std::abs(candidate - near) < std::abs(out - near)) out = candidate;
    found = true;
  }
  if (found) out = std::clamp(out, lower, upper);
  return found;
}

}  // namespace

InverseKinematics::InverseKinematics(const RobotModel& model, const Ur5Geometry& geometry)
    : model_(model), geometry_(geometry) {
  geometry_.verify(model_);
  if (model_.rigidBody(model_.cameraLink()) != model_.rigidBody(model_.flangeLink()))
    throw Error(model_.source(), "the camera link must be fixed to the flange");
  const JointVector zero = JointVector::Zero();
  flange_from_camera_ = model_.linkPoseInBase(zero, model_.flangeLink()).inverse() *
                        model_.linkPoseInBase(zero, model_.cameraLink());
}

std::vector<JointVector> InverseKinematics::solveAtSlider(const Pose& camera, double slider,
                                                          const JointVector& near) const {
  JointVector at_slider = JointVector::Zero();
  at_slider[0] = slider;
  const Pose world_from_arm =
      model_.basePose() * model_.linkPoseInBase(at_slider, model_.armBaseLink());
  const Pose target = world_from_arm.inverse() * camera * flange_from_camera_.inverse();
  const std::vector<ArmJoints> arm =
      ur5InverseKinematics(target, geometry_, std::remainder(near[6], kTwoPi));
  const JointVector lower = model_.lowerLimits(), upper = model_.upperLimits();
  std::vector<JointVector> solutions;
  for (const ArmJoints& a : arm) {
    JointVector q;
    q[0] = slider;
    bool ok = true;
    for (int j = 1; j < kRobotDof && ok; ++j)
      ok = nearestEquivalent(a[j - 1], near[j], lower[j], upper[j], q[j]);
    if (ok) solutions.push_back(q);
  }
  return solutions;
}

std::vector<JointVector> InverseKinematics::solveAll(const Pose& camera, const JointVector& current,
                                                     const IkOptions& options) const {
  options.validate();
  const RobotJoint& slider = model_.joints().front();
  std::vector<double> positions;
  if (current[0] >= slider.lower && current[0] <= slider.upper) positions.push_back(current[0]);
  const int n = std::max(options.slider_samples, 1);
  for (int i = 0; i < n; ++i)
    positions.push_back(n == 1 ? 0.5 * (slider.lower + slider.upper)
                               : slider.lower + (slider.upper - slider.lower) * i / (n - 1));
  std::vector<JointVector> solutions;
  for (const double s : positions) {
    const auto at = solveAtSlider(camera, s, current);
    solutions.insert(solutions.end(), at.begin(), at.end());
  }
  // Nearest first by travel time; the joint-space distance breaks ties.
  const JointVector speed = model_.velocityLimits();
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < solutions.size(); ++i)
    order.emplace_back(
        travelTime(current, solutions[i], speed) + 1e-6 * (current - solutions[i]).norm(), i);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<JointVector> sorted;
  sorted.reserve(solutions.size());
  for (const auto& entry : order) sorted.push_back(solutions[entry.second]);
  return sorted;
}

IkResult InverseKinematics::solve(const Pose& camera, const JointVector& current,
                                  const CollisionChecker* checker, const IkOptions& options) const {
  IkResult result;
  const std::vector<JointVector> solutions = solveAll(camera, current, options);
  result.solutions = static_cast<int>(solutions.size());
  if (solutions.empty()) {
    result.status = IkResult::Status::Unreachable;
    result.reason = "camera pose is out of reach (no IK solution within joint limits)";
    return result;
  }
  const bool check = options.check_collisions && checker != nullptr;
  for (const JointVector& q : solutions) {
    if (check && checker->inCollision(q)) {
      ++result.rejected_in_collision;
      continue;
    }
    result.status = IkResult::Status::Ok;
    result.joints = q;
    return result;
  }
  result.status = IkResult::Status::InCollision;
  result.reason = "every one of the " + std::to_string(solutions.size()) +
                  " IK solutions for the camera pose is in collision";
  return result;
}

}  // namespace fvp
