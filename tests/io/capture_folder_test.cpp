#include <gtest/gtest.h>

#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io_test_support.hpp"

namespace fvp {
namespace fs = std::filesystem;
namespace {

using test::scratchDir;

const StereoCamera kCamera(500, 500, 31.5, 23.5, 64, 48, 0.06);

CaptureFolder makeFolder(const std::string& name, int frames) {
  CaptureFolder folder = CaptureFolder::create(scratchDir(name) / "capture", kCamera);
  for (int i = 0; i < frames; ++i) {
    Pose pose = Pose::Identity();
    pose.translation() = Eigen::Vector3d(0.01 * i, 0, 0);
    folder.writePose(i, pose);
    folder.writeLeftImage(i, cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, 30 + i)));
    folder.writeDisparity(i, cv::Mat(48, 64, CV_32FC1, cv::Scalar(100 + i)));
    folder.writeMask(i, cv::Mat(48, 64, CV_16UC1, cv::Scalar(i)));
  }
  return folder;
}

TEST(CaptureFolder, ListsFramesAndLoadsPartsLazily) {
  const CaptureFolder folder = makeFolder("list", 3);
  EXPECT_EQ(folder.frames(), (std::vector<FrameId>{0, 1, 2}));
  EXPECT_EQ(folder.frames(Stream::RightImage), std::vector<FrameId>{});
  EXPECT_TRUE(fs::exists(folder.root() / "poses" / "000002.yaml"));
  EXPECT_TRUE(fs::exists(folder.root() / "disparities" / "000001.tiff"));
  EXPECT_NEAR(folder.pose(2).translation().x(), 0.02, 1e-15);
  EXPECT_EQ(folder.disparity(1).at<float>(5, 5), 101.0f);
  EXPECT_EQ(folder.mask(2).at<uint16_t>(0, 0), 2);
  EXPECT_EQ(folder.leftImage(1).at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 31));
  EXPECT_DOUBLE_EQ(CaptureFolder::open(folder.root()).camera().baseline(), 0.06);
  EXPECT_NO_THROW(folder.validate());
}

TEST(CaptureFolder, IgnoresForeignAndTemporaryFiles) {
  const CaptureFolder folder = makeFolder("foreign", 1);
  writeTextAtomic(folder.root() / "poses" / "notes.yaml", "x: 1");
  writeTextAtomic(folder.root() / "poses" / ".000001.tmp1_0.yaml", "x: 1");
  EXPECT_EQ(folder.frames(Stream::Pose), std::vector<FrameId>{0});
}

TEST(CaptureFolder, AcceptsNpyAndPngDisparities) {
  const CaptureFolder folder = makeFolder("npy", 1);
  fs::remove(folder.path(Stream::Disparity, 0));
  cv::Mat raw(48, 64, CV_16UC1, cv::Scalar(256 * 50));
  ASSERT_TRUE(cv::imwrite((folder.root() / "disparities" / "000000.png").string(), raw));
  EXPECT_EQ(folder.frames(Stream::Disparity), std::vector<FrameId>{0});
  EXPECT_EQ(folder.disparity(0).at<float>(0, 0), 50.0f);
}

TEST(CaptureFolder, FrameMissingFromARequiredStreamIsNamed) {
  const CaptureFolder folder = makeFolder("missing", 3);
  fs::remove(folder.root() / "masks" / "000001.png");
  try {
    folder.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), folder.root() / "masks" / "000001.png");
    EXPECT_NE(std::string(e.what()).find("missing from masks"), std::string::npos);
  }
  const CaptureFolder no_poses = makeFolder("noposes", 1);
  fs::remove_all(no_poses.root() / "poses");
  EXPECT_THROW(no_poses.validate({Stream::Pose}), Error);
}

TEST(CaptureFolder, ImageSizeMustAgreeWithCameraInfo) {
  const CaptureFolder folder = makeFolder("size", 2);
  folder.writeLeftImage(1, cv::Mat(47, 64, CV_8UC3, cv::Scalar(0)));
  EXPECT_THROW(folder.leftImage(1), Error);
  try {
    folder.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), folder.root() / "images" / "left" / "000001.png");
    EXPECT_NE(std::string(e.what()).find("disagrees with camera_info"), std::string::npos);
  }
}

TEST(CaptureFolder, EightBitMaskFailsValidation) {
  const CaptureFolder folder = makeFolder("mask8", 1);
  ASSERT_TRUE(
      cv::imwrite(folder.path(Stream::Mask, 0).string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(1))));
  EXPECT_THROW(folder.validate(), Error);
}

TEST(CaptureFolder, MissingFolderAndCameraInfoAreNamed) {
  EXPECT_THROW(CaptureFolder::open("/nonexistent/capture"), Error);
  const CaptureFolder folder = makeFolder("nocam", 1);
  fs::remove(folder.root() / "camera_info" / "right.yaml");
  try {
    CaptureFolder::open(folder.root()).camera();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), folder.root() / "camera_info" / "right.yaml");
  }
}

}  // namespace
}  // namespace fvp
