// AprilTag detection and pose on an image rendered by ray casting the tag's
// own bitmap (libapriltag's apriltag_to_image) at a known pose.
#include <gtest/gtest.h>

#include <fvp/perception/apriltag.hpp>

#include "tag_render.hpp"

namespace fvp {
namespace {

TEST(AprilTag, PoseMatchesRenderedTag) {
  const StereoCamera camera(900, 900, 319.5, 239.5, 640, 480, 0.06);
  // Tag 0.3 m ahead, facing the camera (its z towards -z of the camera),
  // turned 25 degrees about its vertical axis and 10 about the view axis.
  Pose facing = Pose::Identity();
  facing.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Pose tag_in_camera = Pose::Identity();
  tag_in_camera.translation() = Eigen::Vector3d(0.02, -0.01, 0.3);
  tag_in_camera.linear() = Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                           Eigen::AngleAxisd(0.44, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                           facing.linear();
  const cv::Mat image = test::renderTag(camera, tag_in_camera, 7, 0.02795);
  Pose camera_pose = Pose::Identity();
  camera_pose.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  camera_pose.linear() = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  const auto tags = detectTags(image, camera, camera_pose);
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0].id, 7);
  EXPECT_EQ(tags[0].family, "tag36h11");
  EXPECT_LT((tags[0].tag_in_camera.translation() - tag_in_camera.translation()).norm(), 0.002);
  EXPECT_LT(rotationDistance(tags[0].tag_in_camera, tag_in_camera), 2.0 * M_PI / 180);
  // The face normal (tag z) points back at the camera.
  EXPECT_LT(tags[0].tag_in_camera.linear().col(2).z(), -0.8);
  const Pose expected_world = camera_pose * tag_in_camera;
  EXPECT_LT((tags[0].tag_in_world.translation() - expected_world.translation()).norm(), 0.002);
  EXPECT_LT(rotationDistance(tags[0].tag_in_world, expected_world), 2.0 * M_PI / 180);
  const Eigen::Vector2d centre = camera.project(tag_in_camera.translation());
  EXPECT_LT((tags[0].center - centre).norm(), 1.0);
}

TEST(AprilTag, NoTagNoDetection) {
  const StereoCamera camera(900, 900, 319.5, 239.5, 640, 480, 0.06);
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(120, 130, 140));
  EXPECT_TRUE(detectTags(blank, camera, Pose::Identity()).empty());
  TagOptions bad;
  bad.family = "tag99";
  EXPECT_THROW(detectTags(blank, camera, Pose::Identity(), bad), std::exception);
}

}  // namespace
}  // namespace fvp
