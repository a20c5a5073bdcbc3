// libapriltag finds the rendered tag where the scene put it.
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fvp/perception/apriltag.hpp>
#include <fvp/sim/renderer.hpp>
#include <optional>

#include "sim_test_support.hpp"

namespace fvp::sim {
namespace {

using Eigen::Vector3d;

struct Detection {
  int id;
  Pose tag_to_camera;  // apriltag's frame: x right, y down, z into the tag
  double margin;       // libapriltag's decision margin
};

std::optional<Detection> detect(const cv::Mat& bgr, const StereoCamera& camera, double size) {
  cv::Mat grey(bgr.rows, bgr.cols, CV_8UC1);
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(v, u);
      grey.at<unsigned char>(v, u) = static_cast<unsigned char>((p[0] + p[1] + p[2]) / 3);
    }
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = 1.0;
  detector->nthreads = 1;
  image_u8_t image = {grey.cols, grey.rows, static_cast<int>(grey.step), grey.data};
  zarray_t* detections = apriltag_detector_detect(detector, &image);
  std::optional<Detection> result;
  if (zarray_size(detections) == 1) {
    apriltag_detection_t* det;
    zarray_get(detections, 0, &det);
    apriltag_detection_info_t info{det, size, camera.fx(), camera.fy(), camera.cx(), camera.cy()};
    apriltag_pose_t pose;
    estimate_tag_pose(&info, &pose);
    Pose p = Pose::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) p.linear()(r, c) = MATD_EL(pose.R, r, c);
      p.translation()[r] = MATD_EL(pose.t, r, 0);
    }
    // Debian's libapriltag does not export matd_destroy; a matd_t is one
    // calloc'd block (flexible array member), so free() releases it.
    std::free(pose.R);
    std::free(pose.t);
    result = Detection{det->id, p, det->decision_margin};
  }
  apriltag_detections_destroy(detections);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return result;
}

void expectTagFound(const Pose& tag_pose, int id, const Pose& camera_pose, double tolerance) {
  Scene scene = test::bareScene({}, tag_pose);
  scene.tag.id = id;
  // A leaf behind the tag, as in a tree.
  Leaf leaf;
  leaf.base = tag_pose * Vector3d(-0.04, 0, -0.02);
  leaf.direction = tag_pose.linear() * Vector3d(1, 0.1, 0);
  leaf.normal = tag_pose.linear() * Vector3d(0, 0, 1);
  leaf.length = 0.08;
  leaf.width = 0.04;
  scene.leaves.push_back(leaf);
  // The field camera's focal length on a smaller image (the tag spans ~200 px).
  const StereoCamera camera = test::croppedCamera(640, 480);
  RenderOptions options;  // noise and antialiasing on, as in a capture
  options.truth = false;
  Rng rng(12);
  const StereoFrame frame = renderStereo(scene, camera, camera_pose, options, rng);
  const auto found = detect(frame.left, camera, scene.tag.size_m);
  ASSERT_TRUE(found.has_value()) << "tag " << id << " not detected";
  EXPECT_EQ(found->id, id);
  const Pose truth_in_camera = camera_pose.inverse() * tag_pose;
  const double error = (found->tag_to_camera.translation() - truth_in_camera.translation()).norm();
  std::printf("tag %d: translation error %.3f mm at %.3f m\n", id, error * 1000,
              truth_in_camera.translation().norm());
  EXPECT_LT(error, tolerance);
  // apriltag's tag frame has y down and z into the tag: ours turned by pi about x.
  const Pose ours = found->tag_to_camera * Pose(Eigen::AngleAxisd(M_PI, Vector3d::UnitX()));
  EXPECT_LT(rotationDistance(ours, truth_in_camera), 0.05);
}

TEST(SimTag, DetectedFaceOnAtThirtyCentimetresWithinTwoMillimetres) {
  Pose tag = Pose::Identity();
  tag.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // x right, y up, facing -y
  tag.translation() = Vector3d(0.02, 0.0, 1.3);
  expectTagFound(tag, 0, test::lookingAlongY(Vector3d(0.0, -0.3, 1.31)), 0.002);
}

TEST(SimTag, DetectedTiltedWithAnotherId) {
  Pose tag = Pose::Identity();
  tag.linear() = Eigen::AngleAxisd(0.4, Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(-0.2, Vector3d::UnitX()) *
                 (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();
  tag.translation() = Vector3d(-0.01, 0.0, 1.2);
  expectTagFound(tag, 17, test::lookingAlongY(Vector3d(0.0, -0.3, 1.2)), 0.002);
}

TEST(SimTag, GeneratedSceneTagIsDetectedFromTheFrontalView) {
  const Scene scene = generateScene(Topology::CentralLeader, Foliage::Medium, 6);
  const StereoCamera camera = StereoCamera::fieldDefault();
  const Pose pose = frontalView(scene, 0.35);
  RenderOptions options;
  options.truth = false;
  Rng rng(3);
  const StereoFrame frame = renderStereo(scene, camera, pose, options, rng);
  const auto found = detect(frame.left, camera, scene.tag.size_m);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->id, scene.tag.id);
  const Pose truth = pose.inverse() * scene.tag.pose;
  EXPECT_LT((found->tag_to_camera.translation() - truth.translation()).norm(), 0.003);
}

// fvp's detector (decimate 2, retrying at full resolution) finds every tag
// that libapriltag finds at full resolution, from 0.3 to 1 m and up to 60
// degrees off the tag's axis, on the field camera's full frame.
TEST(SimTag, FvpFindsEveryTagThatFullResolutionFinds) {
  Pose tag = Pose::Identity();
  tag.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // x right, y up, facing -y
  tag.translation() = Vector3d(0.0, 0.0, 1.3);
  Scene scene = test::bareScene({}, tag);
  scene.tag.id = 5;
  const StereoCamera camera = StereoCamera::fieldDefault();
  RenderOptions options;
  options.truth = false;
  int found_full = 0, found_ours = 0;
  for (const double distance : {0.3, 0.5, 0.7, 1.0})
    for (const double degrees : {0.0, 20.0, 40.0, 60.0}) {
      const double a = degrees * M_PI / 180;
      const Vector3d eye = tag.translation() + distance * Vector3d(std::sin(a), -std::cos(a), 0.05);
      const Pose pose = lookAt(eye, tag.translation());
      Rng rng(static_cast<std::uint64_t>(distance * 100 + degrees));
      const StereoFrame frame = renderStereo(scene, camera, pose, options, rng);
      const auto full = detect(frame.left, camera, scene.tag.size_m);
      const std::vector<TagDetection> ours = detectTags(frame.left, camera, pose);
      // Detections that fvp drops as too weak do not count.
      const bool strong = full && full->margin >= TagOptions{}.min_decision_margin;
      found_full += strong;
      found_ours += !ours.empty();
      if (strong) {
        ASSERT_FALSE(ours.empty()) << distance << " m, " << degrees << " deg";
        EXPECT_EQ(ours.front().id, scene.tag.id);
      }
    }
  std::printf("tags found: %d at full resolution, %d by fvp, of 16 views\n", found_full,
              found_ours);
  EXPECT_GE(found_full, 12);  // the sweep is not vacuous
}

}  // namespace
}  // namespace fvp::sim
