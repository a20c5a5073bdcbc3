// Frame point clouds against the pinhole model evaluated by hand.
#include <gtest/gtest.h>

#include <fvp/perception/point_cloud.hpp>

#include "synthetic.hpp"

namespace fvp {
namespace {

Pose somePose() {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.5, -0.2, 1.1);
  return pose;
}

TEST(PointCloud, PlaneInWorldFrameWithRoiLabels) {
  const StereoCamera camera = test::smallCamera();
  const double depth = 0.4;
  cv::Mat disparity(camera.height(), camera.width(), CV_32FC1,
                    cv::Scalar(camera.disparityFromDepth(depth)));
  cv::Mat mask(disparity.size(), CV_16UC1, cv::Scalar(0));
  mask(cv::Rect(100, 50, 20, 10)).setTo(3);
  disparity(cv::Rect(0, 0, 10, 10)).setTo(0.0f);  // invalid
  const Pose pose = somePose();
  CloudOptions options;
  options.max_range = 10;
  const LabeledCloud cloud = cloudFromFrame(disparity, mask, pose, camera, options);
  EXPECT_EQ(cloud.points.size(), static_cast<std::size_t>(camera.width() * camera.height() - 100));
  ASSERT_EQ(cloud.roi.size(), cloud.points.size());
  EXPECT_TRUE(cloud.origin.isApprox(pose.translation()));
  int roi = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3d local = pose.inverse() * cloud.points[i];
    EXPECT_NEAR(local.z(), depth, 1e-9);
    const double u = camera.fx() * local.x() / local.z() + camera.cx();
    const double v = camera.fy() * local.y() / local.z() + camera.cy();
    EXPECT_NEAR(u, std::round(u), 1e-6);
    const bool inside = u > 99.5 && u < 119.5 && v > 49.5 && v < 59.5;
    EXPECT_EQ(cloud.roi[i], inside ? 1 : 0);
    roi += cloud.roi[i];
  }
  EXPECT_EQ(roi, 200);

  options.stride = 2;
  const LabeledCloud sparse = cloudFromFrame(disparity, cv::Mat(), pose, camera, options);
  EXPECT_EQ(sparse.points.size(), static_cast<std::size_t>(160 * 120 - 25));
  for (auto r : sparse.roi) EXPECT_EQ(r, 0);
}

TEST(PointCloud, DropsFarPointsAndDepthEdges) {
  const StereoCamera camera = test::smallCamera();
  cv::Mat disparity(camera.height(), camera.width(), CV_32FC1,
                    cv::Scalar(camera.disparityFromDepth(0.3)));
  // Right half at 0.5 m (within range), bottom rows at 0.8 m (beyond 0.6 m).
  disparity.colRange(160, 320).setTo(camera.disparityFromDepth(0.5));
  disparity.rowRange(200, 240).setTo(camera.disparityFromDepth(0.8));
  const LabeledCloud cloud = cloudFromFrame(disparity, cv::Mat(), Pose::Identity(), camera);
  // Kept: rows 0..198 (row 199 borders the 0.8 m rows), minus columns 159 and 160
  // on the 0.3/0.5 m step; everything in them is within 0.6 m of the camera
  // except far image corners, which the range test removes.
  int expected = 0;
  for (int v = 0; v < 199; ++v)
    for (int u = 0; u < 320; ++u) {
      if (u == 159 || u == 160) continue;
      const double z = u < 160 ? 0.3 : 0.5;
      if (camera.unproject(u, v, z).norm() <= 0.6) ++expected;
    }
  EXPECT_EQ(static_cast<int>(cloud.points.size()), expected);
  for (const auto& p : cloud.points) EXPECT_LE(p.norm(), 0.6 + 1e-12);

  CloudOptions keep_edges;
  keep_edges.discontinuity_abs = -1;
  keep_edges.max_range = 100;
  EXPECT_EQ(
      cloudFromFrame(disparity, cv::Mat(), Pose::Identity(), camera, keep_edges).points.size(),
      320u * 240u);
  EXPECT_THROW(cloudFromFrame(disparity, cv::Mat(10, 10, CV_16UC1), Pose::Identity(), camera),
               std::exception);
}

}  // namespace
}  // namespace fvp
