// estimatedMoveSeconds against the closed form of a trapezoidal move: a
// camera pose reached by turning the last wrist joint alone by 1 rad, at the
// UR5 limits of data/robots/joint_limits.yaml (1.1 rad/s, 0.25 rad/s^2),
// never reaches cruise speed (1 rad < v^2/a = 4.84 rad), so it takes
// 2 sqrt(1 / 0.25) = 4 s.

#include <gtest/gtest.h>

#include <cmath>
#include <fvp/planning/move_time.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/robot/joint_limits.hpp>

namespace fvp {
namespace {

RobotModel timedRobot() {
  RobotModel model = RobotModel::load(findDataFile("robots/ur5_slider.urdf"));
  JointLimits::load(findDataFile("robots/joint_limits.yaml")).applyTo(model);
  return model;
}

TEST(MoveTime, OneWristTurnTakesTheTrapezoidsTime) {
  const RobotModel model = timedRobot();
  const InverseKinematics ik(model);
  JointVector start;
  start << 0.3, 0.0, -1.6, 1.6, -1.6, -1.57, 0.2;
  JointVector goal = start;
  goal[kRobotDof - 1] += 1.0;
  EXPECT_NEAR(estimatedMoveSeconds(ik, start, model.cameraPose(goal)), 4.0, 1e-3);
  EXPECT_NEAR(estimatedMoveSeconds(ik, start, model.cameraPose(start)), 0.0, 1e-6);
}

TEST(MoveTime, AnUnreachablePoseTakesForever) {
  const RobotModel model = timedRobot();
  const InverseKinematics ik(model);
  JointVector start;
  start << 0.3, 0.0, -1.6, 1.6, -1.6, -1.57, 0.2;
  const Pose far = lookAt({10, 10, 10}, {10, 11, 10});
  EXPECT_TRUE(std::isinf(estimatedMoveSeconds(ik, start, far)));
}

}  // namespace
}  // namespace fvp
