#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>
#include <limits>

namespace fvp {
namespace {

TEST(Pose, NonUnitQuaternionIsNormalised) {
  // 90 degrees about z, scaled by 3.
  const Eigen::Quaterniond q(3 * std::sqrt(0.5), 0, 0, 3 * std::sqrt(0.5));
  const Pose pose = makePose({1, 2, 3}, q);
  EXPECT_NEAR((pose * Eigen::Vector3d::UnitX() - Eigen::Vector3d(1, 3, 3)).norm(), 0, 1e-12);
}

TEST(Pose, NanOrZeroQuaternionIsRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(makePose({0, 0, 0}, Eigen::Quaterniond(nan, 0, 0, 0)), Error);
  EXPECT_THROW(makePose({0, 0, 0}, Eigen::Quaterniond(0, 0, 0, 0)), Error);
  EXPECT_THROW(makePose({nan, 0, 0}, Eigen::Quaterniond(1, 0, 0, 0)), Error);
}

TEST(Pose, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Eigen::Vector3d eye(0.3, -0.4, 1.2), target(0, 0, 1);
  const Pose pose = lookAt(eye, target);
  const Eigen::Vector3d in_camera = pose.inverse() * target;
  EXPECT_NEAR(in_camera.x(), 0, 1e-12);
  EXPECT_NEAR(in_camera.y(), 0, 1e-12);
  EXPECT_NEAR(in_camera.z(), (target - eye).norm(), 1e-12);
  // Image "up" (-y) has a positive world z component; x is horizontal.
  EXPECT_GT(-pose.linear().col(1).z(), 0);
  EXPECT_NEAR(pose.linear().col(0).z(), 0, 1e-12);
  EXPECT_NEAR(pose.linear().determinant(), 1, 1e-12);
}

TEST(Pose, LookAtStraightDownStillGivesARotation) {
  const Pose pose = lookAt({0, 0, 1}, {0, 0, 0});
  EXPECT_NEAR(pose.linear().determinant(), 1, 1e-12);
  EXPECT_NEAR((pose.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
}

TEST(Pose, RotationDistanceIsTheRelativeAngle) {
  Pose a = Pose::Identity(), b = Pose::Identity();
  b.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_NEAR(rotationDistance(a, b), 0.7, 1e-12);
}

}  // namespace
}  // namespace fvp
