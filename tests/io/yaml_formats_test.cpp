// Round trips and error cases of the YAML formats: camera_info, poses,
// attention, ground truth.
#include <gtest/gtest.h>

#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/io/camera_info_io.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/pose_io.hpp>

#include "io_test_support.hpp"

namespace fvp {
namespace {

using test::scratchDir;

// Expects fvp::Error naming `file` and containing `words`.
template <typename F>
void expectError(F&& f, const std::filesystem::path& file, const std::string& words) {
  try {
    f();
    FAIL() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), file);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CameraInfoIo, ReadsTheRosLayout) {
  const auto file = scratchDir("caminfo") / "right.yaml";
  writeTextAtomic(file, R"(image_width: 1440
image_height: 1080
camera_name: right
camera_matrix:
  rows: 3
  cols: 3
  data: [1740.1, 0, 720.5, 0, 1740.2, 540.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1740.1, 0, 720.5, -104.7, 0, 1740.2, 540.5, 0, 0, 0, 1, 0]
)");
  const CameraInfo info = readCameraInfo(file);
  EXPECT_EQ(info.width, 1440);
  EXPECT_EQ(info.height, 1080);
  EXPECT_EQ(info.camera_name, "right");
  EXPECT_DOUBLE_EQ(info.projection[3], -104.7);
  EXPECT_DOUBLE_EQ(info.camera_matrix[4], 1740.2);
}

TEST(CameraInfoIo, RoundTrips) {
  const auto file = scratchDir("caminfo_rt") / "left.yaml";
  CameraInfo info = StereoCamera(1700.25, 1701.5, 700.125, 500.0625, 1400, 1000, 0.06).rightInfo();
  info.distortion = {0.1, -0.2, 0.001, 0.002, 0.3};
  writeCameraInfo(file, info);
  const CameraInfo back = readCameraInfo(file);
  EXPECT_EQ(back.width, info.width);
  EXPECT_EQ(back.camera_name, info.camera_name);
  EXPECT_EQ(back.projection, info.projection);
  EXPECT_EQ(back.camera_matrix, info.camera_matrix);
  EXPECT_EQ(back.distortion, info.distortion);
}

TEST(CameraInfoIo, MissingFileUnparsableAndMissingKeyAreNamed) {
  const auto dir = scratchDir("caminfo_err");
  expectError([&] { readCameraInfo(dir / "none.yaml"); }, dir / "none.yaml", "no such file");
  writeTextAtomic(dir / "bad.yaml", "image_width: [1, 2\n  oops: {");
  expectError([&] { readCameraInfo(dir / "bad.yaml"); }, dir / "bad.yaml", "invalid YAML");
  writeTextAtomic(dir / "nokey.yaml", "image_width: 10\nimage_height: 10\n");
  expectError([&] { readCameraInfo(dir / "nokey.yaml"); }, dir / "nokey.yaml",
              "missing key 'camera_matrix'");
}

TEST(PoseIo, RoundTripsAndNormalises) {
  const auto dir = scratchDir("pose");
  writeTextAtomic(dir / "p.yaml",
                  "translation: {x: 1, y: 2, z: 3}\nquaternion: {w: 2, x: 0, y: 0, z: 0}\n");
  const Pose p = readPose(dir / "p.yaml");
  EXPECT_TRUE(p.linear().isApprox(Eigen::Matrix3d::Identity()));
  Pose q = Pose::Identity();
  q.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  q.translation() = Eigen::Vector3d(-0.25, 0.5, 1e-7);
  writePose(dir / "q.yaml", q);
  EXPECT_TRUE(readPose(dir / "q.yaml").isApprox(q, 1e-15));
  writePoseList(dir / "list.yaml", {p, q});
  const auto list = readPoseList(dir / "list.yaml");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_TRUE(list[1].isApprox(q, 1e-15));
}

TEST(PoseIo, NanAndZeroQuaternionsAreNamed) {
  const auto dir = scratchDir("pose_err");
  writeTextAtomic(dir / "nan.yaml",
                  "translation: {x: 1, y: 2, z: 3}\nquaternion: {w: .nan, x: 0, y: 0, z: 0}\n");
  expectError([&] { readPose(dir / "nan.yaml"); }, dir / "nan.yaml",
              "key 'w' is not a finite number");
  writeTextAtomic(dir / "zero.yaml",
                  "translation: {x: 1, y: 2, z: 3}\nquaternion: {w: 0, x: 0, y: 0, z: 0}\n");
  expectError([&] { readPose(dir / "zero.yaml"); }, dir / "zero.yaml", "zero norm");
  writeTextAtomic(dir / "nokey.yaml", "translation: {x: 1, y: 2, z: 3}\n");
  expectError([&] { readPose(dir / "nokey.yaml"); }, dir / "nokey.yaml",
              "missing key 'quaternion'");
  writeTextAtomic(dir / "type.yaml",
                  "translation: {x: one, y: 2, z: 3}\nquaternion: {w: 1, x: 0, y: 0, z: 0}\n");
  expectError([&] { readPose(dir / "type.yaml"); }, dir / "type.yaml", "wrong type");
}

TEST(AttentionIo, RoundTripsWithAndWithoutTag) {
  const auto dir = scratchDir("attention");
  AttentionRegion region;
  region.center = {0.1, -0.2, 1.3};
  region.radius = 0.055;
  writeAttention(dir / "a.yaml", region);
  AttentionRegion back = readAttention(dir / "a.yaml");
  EXPECT_EQ(back.center, region.center);
  EXPECT_EQ(back.radius, region.radius);
  EXPECT_FALSE(back.tag_pose);
  Pose tag = Pose::Identity();
  tag.translation() = Eigen::Vector3d(0.12, -0.21, 1.31);
  region.tag_pose = tag;
  writeAttention(dir / "b.yaml", region);
  back = readAttention(dir / "b.yaml");
  ASSERT_TRUE(back.tag_pose);
  EXPECT_TRUE(back.tag_pose->isApprox(tag));
  writeTextAtomic(dir / "neg.yaml", "center: {x: 0, y: 0, z: 0}\nradius: -1\n");
  expectError([&] { readAttention(dir / "neg.yaml"); }, dir / "neg.yaml", "radius");
}

TEST(GroundTruthIo, RoundTrips) {
  const auto dir = scratchDir("truth");
  GroundTruth truth;
  truth.fruitlets.push_back({0, {0.1, 0.2, 0.3}, 9.5, "purple"});
  truth.fruitlets.push_back({1, {0.11, 0.2, 0.3}, 12.25, "teal"});
  TagTruth tag;
  tag.id = 7;
  tag.pose.translation() = Eigen::Vector3d(0, 0.05, 1.2);
  truth.tag = tag;
  writeGroundTruth(dir / "gt.yaml", truth);
  const GroundTruth back = readGroundTruth(dir / "gt.yaml");
  ASSERT_EQ(back.fruitlets.size(), 2u);
  EXPECT_EQ(back.fruitlets[1].center, truth.fruitlets[1].center);
  EXPECT_EQ(back.fruitlets[1].diameter_mm, 12.25);
  EXPECT_EQ(back.fruitlets[1].color, "teal");
  ASSERT_TRUE(back.tag);
  EXPECT_EQ(back.tag->family, "tag36h11");
  EXPECT_EQ(back.tag->id, 7);
  EXPECT_DOUBLE_EQ(back.tag->size_m, 0.02795);
  EXPECT_TRUE(back.tag->pose.isApprox(tag.pose));
}

}  // namespace
}  // namespace fvp
