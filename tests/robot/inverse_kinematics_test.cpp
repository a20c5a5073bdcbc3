#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <fvp/robot/ur5_ik.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Largest joint difference modulo 2 pi.
double angularGap(const ArmJoints& a, const ArmJoints& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * kPi)));
  return worst;
}

Pose toPose(const Eigen::Matrix4d& m) {
  Pose pose = Pose::Identity();
  pose.matrix() = m;
  return pose;
}

TEST(Ur5Ik, RoundTripOverTenThousandRandomConfigurations) {
  const RobotModel& model = test::robot();
  Rng rng(11);
  double worst_position = 0.0, worst_rotation = 0.0, worst_match = 0.0;
  std::size_t most_solutions = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const JointVector q = model.randomConfiguration(rng);
    const ArmJoints arm = q.tail<6>();
    const Pose target = toPose(test::ur5Dh(arm));  // independent FK
    const std::vector<ArmJoints> solutions = ur5InverseKinematics(target);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    most_solutions = std::max(most_solutions, solutions.size());
    ASSERT_LE(solutions.size(), 8u);
    double best = INFINITY;
    for (const ArmJoints& s : solutions) {
      // FK of the URDF model (slider fixed) for each solution.
      JointVector full = q;
      full.tail<6>() = s;
      const Pose reached = model.linkPoseInBase(full, model.armBaseLink()).inverse() *
                           model.linkPoseInBase(full, model.flangeLink());
      worst_position =
          std::max(worst_position, (reached.translation() - target.translation()).norm());
      worst_rotation = std::max(worst_rotation, rotationDistance(reached, target));
      best = std::min(best, angularGap(s, arm));
    }
    worst_match = std::max(worst_match, best);
  }
  RecordProperty("worst_position_error_m", test::sci(worst_position));
  RecordProperty("worst_rotation_error_rad", test::sci(worst_rotation));
  RecordProperty("worst_original_gap_rad", test::sci(worst_match));
  EXPECT_LT(worst_position, 1e-6);
  EXPECT_LT(worst_rotation, 1e-6);
  EXPECT_LT(worst_match, 1e-6) << "an original configuration was not among the solutions";
  EXPECT_EQ(most_solutions, 8u);  // shoulder x wrist x elbow; some poses have fewer
}

TEST(Ur5Ik, FarPosesHaveNoSolution) {
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(1.2, 0.3, 0.4);  // beyond a2 + a3 + wrist
  EXPECT_TRUE(ur5InverseKinematics(far).empty());
  Pose inside = Pose::Identity();
  inside.translation() = Eigen::Vector3d(0.0, 0.05, 0.3);  // inside the shoulder cylinder r < d4
  EXPECT_TRUE(ur5InverseKinematics(inside).empty());
}

TEST(Ur5Ik, WristSingularityUsesTheHint) {
  ArmJoints q;
  q << 0.3, -1.0, 1.2, 0.4, 0.0, 0.7;  // q5 = 0: q4 and q6 coupled
  const Pose target = toPose(test::ur5Dh(q));
  const auto solutions = ur5InverseKinematics(target, Ur5Geometry(), 0.7);
  ASSERT_FALSE(solutions.empty());
  double best = INFINITY;
  for (const auto& s : solutions) {
    EXPECT_LT((toPose(test::ur5Dh(s)).matrix() - target.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    best = std::min(best, angularGap(s, q));
  }
  EXPECT_LT(best, 1e-9);
}

TEST(InverseKinematics, CameraRoundTripWithSliderOverTenThousandConfigurations) {
  RobotModel model = test::robot();
  Pose base = Pose::Identity();
  base.translate(Eigen::Vector3d(0.3, 1.0, 0.2));
  base.rotate(Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()));
  model.setBasePose(base);
  const InverseKinematics ik(model);
  Rng rng(12);
  double worst_position = 0.0, worst_rotation = 0.0;
  int original_found = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const JointVector q = model.randomConfiguration(rng);
    const Pose camera = toPose(base.matrix() * test::cameraInBase(q));
    const auto solutions = ik.solveAtSlider(camera, q[0], q);
    ASSERT_FALSE(solutions.empty());
    bool found = false;
    for (const JointVector& s : solutions) {
      ASSERT_TRUE(model.withinLimits(s));
      const Pose reached = model.cameraPose(s);
      worst_position =
          std::max(worst_position, (reached.translation() - camera.translation()).norm());
      worst_rotation = std::max(worst_rotation, rotationDistance(reached, camera));
      // Each angle is the 2*pi-equivalent nearest the given joints, so the
      // original comes back exactly, not just modulo 2*pi.
      found = found || (s - q).cwiseAbs().maxCoeff() < 1e-6;
    }
    original_found += found;
  }
  RecordProperty("worst_position_error_m", test::sci(worst_position));
  RecordProperty("worst_rotation_error_rad", test::sci(worst_rotation));
  EXPECT_LT(worst_position, 1e-6);
  EXPECT_LT(worst_rotation, 1e-6);
  EXPECT_EQ(original_found, 10000);
}

TEST(InverseKinematics, SliderSearchReachesPosesTheFixedSliderCannot) {
  const RobotModel& model = test::robot();
  const InverseKinematics ik(model);
  // A camera 1.1 m along the rail from the centre, looking down: out of
  // reach with the carriage at 0, reachable with it near the end.
  const Pose camera = lookAt(Eigen::Vector3d(1.1, 0.3, 0.5), Eigen::Vector3d(1.1, 0.3, 0.0),
                             Eigen::Vector3d::UnitX());
  const JointVector current = JointVector::Zero();
  EXPECT_TRUE(ik.solveAtSlider(camera, 0.0, current).empty());
  IkOptions options;
  options.check_collisions = false;
  const IkResult result = ik.solve(camera, current, nullptr, options);
  ASSERT_TRUE(result.ok()) << result.reason;
  EXPECT_GT(result.joints[0], 0.2);
  EXPECT_LT((model.cameraPose(result.joints).translation() - camera.translation()).norm(), 1e-6);
  // Sorted nearest-first in travel time.
  const auto all = ik.solveAll(camera, current, options);
  const JointVector speed = model.velocityLimits();
  for (std::size_t i = 1; i < all.size(); ++i)
    EXPECT_LE(travelTime(current, all[i - 1], speed), travelTime(current, all[i], speed) + 1e-6);
  EXPECT_NEAR(travelTime(current, result.joints, speed), travelTime(current, all.front(), speed),
              1e-9);
}

TEST(InverseKinematics, ChoosesTheNearestCollisionFreeSolution) {
  const RobotModel& model = test::robot();
  const InverseKinematics ik(model);
  const CollisionChecker checker(model);
  JointVector current;
  current << 0.1, 0.2, -1.9, 1.6, -1.2, -1.5708, 0.3;
  ASSERT_FALSE(checker.inCollision(current));
  // Asking for the current camera pose returns the current joints.
  const IkResult same = ik.solve(model.cameraPose(current), current, &checker);
  ASSERT_TRUE(same.ok()) << same.reason;
  EXPECT_LT((same.joints - current).cwiseAbs().maxCoeff(), 1e-6);
  // Brute force over the same slider grid: the answer is the nearest free one.
  const Pose goal = lookAt(Eigen::Vector3d(0.3, 0.55, 0.6), Eigen::Vector3d(0.3, 1.0, 0.6));
  const IkResult result = ik.solve(goal, current, &checker);
  ASSERT_TRUE(result.ok()) << result.reason;
  double best = INFINITY;
  for (const JointVector& q : ik.solveAll(goal, current))
    if (!checker.inCollision(q))
      best = std::min(best, travelTime(current, q, model.velocityLimits()));
  EXPECT_NEAR(travelTime(current, result.joints, model.velocityLimits()), best, 1e-9);
  EXPECT_FALSE(checker.inCollision(result.joints));
}

TEST(InverseKinematics, UnreachableAndCollidingGoalsFailWithAReason) {
  const RobotModel& model = test::robot();
  const InverseKinematics ik(model);
  const CollisionChecker checker(model);
  const JointVector current = JointVector::Zero();
  const Pose far = lookAt(Eigen::Vector3d(3.0, 2.0, 1.0), Eigen::Vector3d(4.0, 2.0, 1.0));
  const IkResult unreachable = ik.solve(far, current, &checker);
  EXPECT_EQ(unreachable.status, IkResult::Status::Unreachable);
  EXPECT_FALSE(unreachable.reason.empty());
  // A camera 5 cm above the floor, over the slider rail (whose top is at
  // 8 cm), looking down: reachable, but the camera body is then in the rail.
  const Pose floor = lookAt(Eigen::Vector3d(0.3, 0.0, 0.05), Eigen::Vector3d(0.3, 0.0, -1.0),
                            Eigen::Vector3d::UnitX());
  const IkResult colliding = ik.solve(floor, current, &checker);
  EXPECT_EQ(colliding.status, IkResult::Status::InCollision);
  EXPECT_GT(colliding.rejected_in_collision, 0);
  EXPECT_FALSE(colliding.reason.empty());
}

TEST(InverseKinematics, RejectsAUrdfThatIsNotTheUr5) {
  std::ifstream in(test::urdfPath());
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string elbow = "<origin xyz=\"-0.425 0 0\"";
  ASSERT_NE(urdf.find(elbow), std::string::npos);
  urdf.replace(urdf.find(elbow), elbow.size(), "<origin xyz=\"-0.430 0 0\"");
  const RobotModel wrong = RobotModel::parse(urdf, "long_upper_arm.urdf");
  EXPECT_THROW(InverseKinematics ik(wrong), Error);
}

}  // namespace
}  // namespace fvp
