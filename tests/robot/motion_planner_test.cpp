#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/motion_planner.hpp>

#include "test_support.hpp"

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

JointVector ready(double pan) {
  JointVector q;
  q << 0.0, pan, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0.0;
  return q;
}

// A pillar of occupied voxels (1 cm) where the camera is with the arm panned
// to 0, so the straight sweep from pan -pi/2 to +pi/2 runs into it.
std::shared_ptr<octomap::OcTree> pillar(const RobotModel& model) {
  const Eigen::Vector3d c = model.cameraPose(ready(0.0)).translation();
  auto tree = std::make_shared<octomap::OcTree>(0.01);
  for (double x = c.x() - 0.06; x <= c.x() + 0.06; x += 0.01)
    for (double y = c.y() - 0.06; y <= c.y() + 0.06; y += 0.01)
      for (double z = c.z() - 0.25; z <= c.z() + 0.15; z += 0.01) tree->updateNode(x, y, z, true);
  return tree;
}

class MotionPlannerTest : public ::testing::Test {
 protected:
  MotionPlannerTest() : checker_(test::robot()) { checker_.setEnvironment(pillar(test::robot())); }
  CollisionChecker checker_;
};

TEST_F(MotionPlannerTest, PlansAroundAnObstacleAndThePathRechecksFree) {
  const MotionPlanner planner(checker_);
  const JointVector start = ready(-kPi / 2), goal = ready(kPi / 2);
  // The straight line is blocked, so this needs a real search.
  ASSERT_FALSE(planner.pathValid({start, goal}, 0.01));
  PlanOptions options;
  options.time_limit = 10.0;
  const PlanResult result = planner.plan(start, goal, options);
  ASSERT_TRUE(result.ok()) << result.reason;
  const auto& path = result.trajectory.waypoints();
  EXPECT_LT((path.front() - start).norm(), 1e-12);
  EXPECT_LT((path.back() - goal).norm(), 1e-12);
  // Re-check at 5x finer joint steps than the planner used, with an
  // independent copy of the checker.
  const CollisionChecker recheck(checker_);
  const RobotModel& model = test::robot();
  int checked = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const JointVector delta = path[i] - path[i - 1];
    const int steps = static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / 0.002)) + 1;
    for (int k = 0; k <= steps; ++k) {
      const JointVector q = path[i - 1] + delta * (static_cast<double>(k) / steps);
      ASSERT_TRUE(model.withinLimits(q));
      ASSERT_FALSE(recheck.inCollision(q)) << "segment " << i << " step " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  // The timed trajectory is on that path, within the joint limits, and takes
  // at least as long as the slowest joint needs at full speed.
  EXPECT_GT(result.duration(), travelTime(start, goal, model.velocityLimits()));
  for (double t = 0.0; t <= result.duration(); t += 0.01) {
    const JointVector q = result.trajectory.position(t);
    ASSERT_FALSE(recheck.inCollision(q)) << "t = " << t;
    EXPECT_TRUE(
        (result.trajectory.velocity(t).cwiseAbs().array() <= model.velocityLimits().array() + 1e-9)
            .all());
  }
}

TEST_F(MotionPlannerTest, SameSeedSamePath) {
  const MotionPlanner planner(checker_);
  PlanOptions options;
  options.time_limit = 10.0;
  options.seed = 4;
  const PlanResult a = planner.plan(ready(-kPi / 2), ready(kPi / 2), options);
  const PlanResult b = planner.plan(ready(-kPi / 2), ready(kPi / 2), options);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.trajectory.waypoints().size(), b.trajectory.waypoints().size());
  for (std::size_t i = 0; i < a.trajectory.waypoints().size(); ++i)
    EXPECT_EQ(a.trajectory.waypoints()[i], b.trajectory.waypoints()[i]);
}

// The joint space is built once per planner: a plan must not depend on the
// plans before it, on a move of the planner, or on a stale environment.
TEST_F(MotionPlannerTest, PlansDependOnlyOnTheirInputsAcrossReuseAndMoves) {
  PlanOptions options;
  options.time_limit = 10.0;
  options.seed = 4;
  const PlanResult fresh = MotionPlanner(checker_).plan(ready(-kPi / 2), ready(kPi / 2), options);
  ASSERT_TRUE(fresh.ok()) << fresh.reason;

  MotionPlanner used(checker_);
  PlanOptions other = options;
  other.seed = 9;
  other.check_resolution = 0.05;
  ASSERT_TRUE(used.plan(ready(kPi / 2), ready(-kPi / 2), other).ok());
  const MotionPlanner moved(std::move(used));
  const PlanResult again = moved.plan(ready(-kPi / 2), ready(kPi / 2), options);
  ASSERT_TRUE(again.ok()) << again.reason;
  EXPECT_EQ(again.trajectory.waypoints(), fresh.trajectory.waypoints());

  MotionPlanner cleared(checker_);
  cleared.checker().setEnvironment(std::make_shared<octomap::OcTree>(0.01));
  EXPECT_EQ(cleared.plan(ready(-kPi / 2), ready(kPi / 2), options).trajectory.waypoints().size(),
            2u);  // nothing left in the way: the straight line
}

TEST_F(MotionPlannerTest, FreeStraightLineNeedsNoSearch) {
  const MotionPlanner planner(checker_);
  const PlanResult result = planner.plan(ready(-kPi / 2), ready(-kPi / 2 + 0.5));
  ASSERT_TRUE(result.ok()) << result.reason;
  EXPECT_EQ(result.trajectory.waypoints().size(), 2u);
  // 0.5 rad, pi rad/s, pi rad/s^2: a triangle of 2*sqrt(0.5/pi) s.
  EXPECT_NEAR(result.duration(), 2.0 * std::sqrt(0.5 / kPi), 1e-9);
}

TEST_F(MotionPlannerTest, FailuresComeBackAsStatusesWithReasons) {
  const MotionPlanner planner(checker_);
  const JointVector start = ready(-kPi / 2);
  // A pose 3 m away: no IK solution.
  const PlanResult far =
      planner.planToPose(start, lookAt(Eigen::Vector3d(3, 3, 1), Eigen::Vector3d(4, 3, 1)));
  EXPECT_EQ(far.status, PlanStatus::GoalUnreachable);
  EXPECT_FALSE(far.reason.empty());
  EXPECT_TRUE(far.trajectory.empty());
  // A joint goal inside the pillar.
  const PlanResult into = planner.plan(start, ready(0.0));
  EXPECT_EQ(into.status, PlanStatus::GoalInCollision);
  EXPECT_NE(into.reason.find("environment"), std::string::npos) << into.reason;
  // A camera pose inside the pillar: every IK solution collides.
  const Pose inside = test::robot().cameraPose(ready(0.0));
  const PlanResult pose_into = planner.planToPose(start, inside);
  EXPECT_EQ(pose_into.status, PlanStatus::GoalInCollision);
  // Start in collision, or outside the limits.
  EXPECT_EQ(planner.plan(ready(0.0), start).status, PlanStatus::StartInvalid);
  JointVector beyond = start;
  beyond[0] = 0.7;
  EXPECT_EQ(planner.plan(beyond, start).status, PlanStatus::StartInvalid);
  EXPECT_EQ(planner.plan(start, beyond).status, PlanStatus::GoalInvalid);
  // No time to search.
  PlanOptions hurry;
  hurry.time_limit = 1e-9;
  const PlanResult rushed = planner.plan(start, ready(kPi / 2), hurry);
  EXPECT_EQ(rushed.status, PlanStatus::NoPath);
  EXPECT_NE(rushed.reason.find("RRTConnect"), std::string::npos);
  // Unknown planner names are bad input, not a status.
  PlanOptions unknown;
  unknown.planner = "NoSuchPlanner";
  EXPECT_THROW(planner.plan(start, ready(kPi / 2), unknown), Error);
  EXPECT_STREQ(toString(PlanStatus::NoPath), "no path within the time limit");
}

TEST_F(MotionPlannerTest, PlanToPoseEndsAtTheCameraPose) {
  const MotionPlanner planner(checker_);
  const JointVector start = ready(-kPi / 2);
  const Pose goal = lookAt(Eigen::Vector3d(0.2, -0.5, 0.7), Eigen::Vector3d(0.2, -1.0, 0.7));
  PlanOptions options;
  options.time_limit = 10.0;
  const PlanResult result = planner.planToPose(start, goal, options);
  ASSERT_TRUE(result.ok()) << result.reason;
  const Pose reached = test::robot().cameraPose(result.trajectory.waypoints().back());
  EXPECT_LT((reached.translation() - goal.translation()).norm(), 1e-6);
  EXPECT_LT(rotationDistance(reached, goal), 1e-6);
}

}  // namespace
}  // namespace fvp
