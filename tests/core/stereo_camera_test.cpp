#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/core/stereo_camera.hpp>

namespace fvp {
namespace {

TEST(StereoCamera, ProjectsAndUnprojectsByThePinholeModel) {
  const StereoCamera cam(1000, 900, 320, 240, 640, 480, 0.05);
  // A point 1 m ahead, 0.1 m right and 0.2 m down lands at cx + f*x/z, cy + f*y/z.
  const Eigen::Vector2d px = cam.project({0.1, 0.2, 1.0});
  EXPECT_DOUBLE_EQ(px.x(), 320 + 100);
  EXPECT_DOUBLE_EQ(px.y(), 240 + 180);
  const Eigen::Vector3d back = cam.unproject(px.x(), px.y(), 1.0);
  EXPECT_NEAR((back - Eigen::Vector3d(0.1, 0.2, 1.0)).norm(), 0, 1e-12);
  EXPECT_NEAR(cam.ray(320, 240).z(), 1.0, 1e-12);
}

TEST(StereoCamera, DisparityIsFocalTimesBaselineOverDepth) {
  const StereoCamera cam = StereoCamera::fieldDefault();
  EXPECT_NEAR(cam.disparityFromDepth(0.3), 1740 * 0.06 / 0.3, 1e-9);  // 348 px
  EXPECT_NEAR(cam.depthFromDisparity(cam.disparityFromDepth(0.47)), 0.47, 1e-12);
}

TEST(StereoCamera, BaselineComesFromTheRightProjection) {
  CameraInfo left, right;
  left.width = right.width = 1440;
  left.height = right.height = 1080;
  left.projection = {1740, 0, 720, 0, 0, 1741, 540, 0, 0, 0, 1, 0};
  right.projection = left.projection;
  right.projection[3] = -104.7;
  const StereoCamera cam = StereoCamera::fromCameraInfo(left, right);
  EXPECT_DOUBLE_EQ(cam.baseline(), 104.7 / 1740);
  EXPECT_DOUBLE_EQ(cam.fy(), 1741);
  EXPECT_DOUBLE_EQ(cam.cy(), 540);
  right.projection[3] = 0;
  EXPECT_THROW(StereoCamera::fromCameraInfo(left, right), Error);
  right.width = 100;
  EXPECT_THROW(StereoCamera::fromCameraInfo(left, right), Error);
}

TEST(StereoCamera, CameraInfoPairRoundTrips) {
  const StereoCamera cam(1500, 1501, 700.5, 500.25, 1400, 1000, 0.07);
  const StereoCamera back = StereoCamera::fromCameraInfo(cam.leftInfo(), cam.rightInfo());
  EXPECT_DOUBLE_EQ(back.fx(), 1500);
  EXPECT_DOUBLE_EQ(back.fy(), 1501);
  EXPECT_DOUBLE_EQ(back.cx(), 700.5);
  EXPECT_DOUBLE_EQ(back.cy(), 500.25);
  EXPECT_NEAR(back.baseline(), 0.07, 1e-15);
}

TEST(StereoCamera, ScaledCameraSeesTheSameRaysOnScaledPixelEdges) {
  const StereoCamera full = StereoCamera::fieldDefault();
  const StereoCamera half = full.scaled(0.5);
  EXPECT_EQ(half.width(), 720);
  EXPECT_EQ(half.height(), 540);
  EXPECT_EQ(half.baseline(), full.baseline());
  // A pixel's edges scale with the image: u' + 0.5 = (u + 0.5) / 2.
  const Eigen::Vector3d p(0.03, -0.02, 0.4);
  EXPECT_NEAR(half.project(p).x() + 0.5, (full.project(p).x() + 0.5) / 2, 1e-12);
  EXPECT_NEAR(half.project(p).y() + 0.5, (full.project(p).y() + 0.5) / 2, 1e-12);
  EXPECT_NEAR(half.disparityFromDepth(0.4), full.disparityFromDepth(0.4) / 2, 1e-12);
}

}  // namespace
}  // namespace fvp
