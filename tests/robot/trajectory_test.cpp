#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/robot/trajectory.hpp>

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

JointVector limits(double value) { return JointVector::Constant(value); }

JointVector along(int joint, double value) {
  JointVector q = JointVector::Zero();
  q[joint] = value;
  return q;
}

TEST(Trajectory, TriangularProfileWhenCruiseSpeedIsNeverReached) {
  // pi rad at 180 deg/s and pi rad/s^2: accelerate 1 s, decelerate 1 s.
  const auto t =
      Trajectory::fromPath({JointVector::Zero(), along(2, kPi)}, limits(kPi), limits(kPi));
  EXPECT_NEAR(t.duration(), 2.0, 1e-12);
  EXPECT_NEAR(t.position(1.0)[2], kPi / 2, 1e-12);
  EXPECT_NEAR(t.velocity(1.0)[2], kPi, 1e-12);
  EXPECT_NEAR(t.acceleration(0.5)[2], kPi, 1e-12);
  EXPECT_NEAR(t.acceleration(1.5)[2], -kPi, 1e-12);
}

TEST(Trajectory, TrapezoidalProfileWithCruise) {
  // 2 pi rad: 1 s ramp up (pi/2 rad), 1 s cruise at pi rad/s (pi rad), 1 s ramp down.
  const auto t =
      Trajectory::fromPath({JointVector::Zero(), along(1, 2 * kPi)}, limits(kPi), limits(kPi));
  EXPECT_NEAR(t.duration(), 3.0, 1e-12);
  EXPECT_NEAR(t.position(1.0)[1], kPi / 2, 1e-12);
  EXPECT_NEAR(t.position(2.0)[1], 3 * kPi / 2, 1e-12);
  EXPECT_NEAR(t.velocity(1.5)[1], kPi, 1e-12);
  EXPECT_NEAR(t.position(3.0)[1], 2 * kPi, 1e-12);
}

TEST(Trajectory, JointsMoveTogetherAndTheSlowestSetsTheTime) {
  JointVector vmax = limits(kPi), amax = limits(kPi);
  vmax[0] = 0.5;  // slider m/s
  amax[0] = 1.0;
  JointVector goal;
  goal << 0.8, 0.3, -0.2, 0.1, 0.0, 0.5, -0.4;
  const auto t = Trajectory::fromPath({JointVector::Zero(), goal}, vmax, amax);
  // The slider alone: 0.8 m with 0.5 m/s, 1 m/s^2 -> 0.8/0.5 + 0.5/1 = 2.1 s.
  EXPECT_NEAR(t.duration(), 2.1, 1e-12);
  for (double time = 0.0; time <= t.duration(); time += 0.01) {
    const JointVector q = t.position(time);
    // On the straight segment: q = s * goal for one common s.
    const double s = q[0] / goal[0];
    EXPECT_LT((q - s * goal).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE((t.velocity(time).cwiseAbs().array() <= vmax.array() + 1e-12).all());
    EXPECT_TRUE((t.acceleration(time).cwiseAbs().array() <= amax.array() + 1e-12).all());
  }
}

TEST(Trajectory, RestsAtEveryWaypointAndIsContinuous) {
  const std::vector<JointVector> path = {JointVector::Zero(), along(1, 1.0),
                                         along(1, 1.0) + along(2, -0.5), along(2, -0.5)};
  const auto t = Trajectory::fromPath(path, limits(kPi), limits(2.0));
  ASSERT_EQ(t.times().size(), 4u);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_LT((t.position(t.times()[i]) - path[i]).norm(), 1e-12);
    EXPECT_LT(t.velocity(t.times()[i]).norm(), 1e-9);
  }
  JointVector previous = t.position(0.0);
  const double dt = 1e-3;
  for (double time = dt; time <= t.duration(); time += dt) {
    const JointVector q = t.position(time);
    EXPECT_LT((q - previous).cwiseAbs().maxCoeff(), kPi * dt + 1e-9);  // velocity-bounded steps
    previous = q;
  }
  const auto samples = t.sample(0.05);
  EXPECT_LT((samples.front() - path.front()).norm(), 1e-12);
  EXPECT_LT((samples.back() - path.back()).norm(), 1e-12);
}

TEST(Trajectory, DegenerateInputs) {
  const auto still = Trajectory::fromPath({along(3, 0.2)}, limits(1), limits(1));
  EXPECT_EQ(still.duration(), 0.0);
  EXPECT_LT((still.position(5.0) - along(3, 0.2)).norm(), 1e-15);
  const auto repeated = Trajectory::fromPath({along(3, 0.2), along(3, 0.2)}, limits(1), limits(1));
  EXPECT_EQ(repeated.duration(), 0.0);
  EXPECT_THROW(Trajectory::fromPath({}, limits(1), limits(1)), Error);
  EXPECT_THROW(Trajectory::fromPath({JointVector::Zero()}, limits(0), limits(1)), Error);
}

}  // namespace
}  // namespace fvp
