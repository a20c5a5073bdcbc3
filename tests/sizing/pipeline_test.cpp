#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fvp/core/error.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/sizing/pipeline.hpp>

namespace fvp {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("fvp_sizing_pipeline_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(Pipeline, OutputFolderForOneOrSeveralCaptures) {
  EXPECT_FALSE(outputFolderFor("captures/a", std::nullopt, true));
  EXPECT_EQ(*outputFolderFor("captures/a", fs::path("out"), false), fs::path("out"));
  EXPECT_EQ(*outputFolderFor("captures/a", fs::path("out"), true), fs::path("out/a"));
  EXPECT_EQ(*outputFolderFor("captures/b/", fs::path("out"), true), fs::path("out/b"));
}

TEST(Pipeline, InputsComeFromTheOutputFolderFirst) {
  TempDir dir;
  const fs::path capture = dir.path / "capture", out = dir.path / "out";
  CaptureFolder::create(capture, StereoCamera::fieldDefault());
  const SizingWorkspace ws(capture, out);
  EXPECT_FALSE(ws.hasInput("sizes.csv"));
  EXPECT_THROW(ws.input("sizes.csv"), Error);
  writeSizes(capture / "sizes.csv", {});
  EXPECT_EQ(ws.input("sizes.csv"), capture / "sizes.csv");
  writeSizes(out / "sizes.csv", {});
  EXPECT_EQ(ws.input("sizes.csv"), out / "sizes.csv");
  EXPECT_EQ(ws.output("metrics.json"), out / "metrics.json");
  EXPECT_THROW(SizingWorkspace(dir.path / "none"), Error);
}

// Two frames of one disc, the second camera moved 2 cm right: the centroid
// step lifts both to the same world point and the registration keeps it.
TEST(Pipeline, CentroidsAndRegistrationOfACaptureFolder) {
  TempDir dir;
  const StereoCamera camera(800, 800, 99.5, 79.5, 200, 160, 0.06);
  CaptureFolder folder = CaptureFolder::create(dir.path / "c", camera);
  const Eigen::Vector3d disc(0.01, 0, 0.4);
  for (int frame = 0; frame < 2; ++frame) {
    Pose pose = Pose::Identity();
    pose.translation() = Eigen::Vector3d(0.02 * frame, 0, 0);
    const Eigen::Vector2d centre = camera.project(pose.inverse() * disc);
    cv::Mat labels = cv::Mat::zeros(160, 200, CV_16UC1);
    cv::Mat disparity = cv::Mat::zeros(160, 200, CV_32FC1);
    for (int row = 0; row < 160; ++row)
      for (int col = 0; col < 200; ++col)
        if (std::hypot(col - centre.x(), row - centre.y()) <= 10) {
          labels.at<std::uint16_t>(row, col) = 1;
          disparity.at<float>(row, col) = static_cast<float>(camera.disparityFromDepth(0.4));
        }
    folder.writePose(frame, pose);
    folder.writeMask(frame, labels);
    folder.writeDisparity(frame, disparity);
  }
  const SizingWorkspace ws(folder.root());
  SizingOptions options;  // a flat disc: its centroid is its centre
  options.centroids.surface_to_centre = false;
  const std::vector<CentroidRow> centroids = ensureCentroids(ws, options);
  ASSERT_EQ(centroids.size(), 2u);
  for (const CentroidRow& c : centroids) EXPECT_LT((c.position - disc).norm(), 2e-4);
  EXPECT_TRUE(fs::exists(folder.file("centroids.csv")));
  const std::vector<RegistrationRow> registration = ensureRegistration(ws, options);
  ASSERT_EQ(registration.size(), 2u);
  for (const RegistrationRow& r : registration) EXPECT_LT(r.offset.norm(), 2e-4);
  // Two frames are too few for a cluster (three views at least).
  for (const AssociationRow& a : ensureAssociations(ws, options)) EXPECT_EQ(a.fruitlet, -1);
  EXPECT_TRUE(ensureSizes(ws, options).empty());
}

// A finished fvp-experiment trial keeps its tables but not its masks: it is
// sized again from its ellipses.csv, with today's final-size rules.
TEST(Pipeline, AFolderWithoutMasksIsSizedFromItsEllipses) {
  TempDir dir;
  CaptureFolder folder = CaptureFolder::create(dir.path / "c", StereoCamera::fieldDefault());
  std::vector<CentroidRow> centroids;
  std::vector<AssociationRow> associations;
  std::vector<EllipseRow> ellipses;
  for (int frame = 0; frame < 3; ++frame) {
    folder.writePose(frame, Pose::Identity());
    centroids.push_back({frame, 1, Eigen::Vector3d(0.01, 0, 0.4), 500});
    associations.push_back({frame, 1, 0});
    EllipseRow e;
    e.frame = frame;
    e.detection = 1;
    e.major_px = 40;
    e.minor_px = frame == 2 ? 20 : 38;  // frame 2: a flat sliver
    e.size_mm = 9.0 + 0.1 * frame;
    ellipses.push_back(e);
  }
  writeCentroids(folder.file("centroids.csv"), centroids);
  writeRegistration(
      folder.file("registration.csv"),
      {{0, Eigen::Vector3d::Zero()}, {1, Eigen::Vector3d::Zero()}, {2, Eigen::Vector3d::Zero()}});
  writeAssociations(folder.file("associations.csv"), associations);
  writeEllipses(folder.file("ellipses.csv"), ellipses);
  const SizingWorkspace ws(folder.root(), dir.path / "out");
  const std::vector<SizeRow> sizes = writeSizingStep(ws, SizingOptions{});
  ASSERT_EQ(sizes.size(), 1u);
  EXPECT_DOUBLE_EQ(sizes[0].size_mm, 9.1);
  EXPECT_EQ(readEllipses(dir.path / "out" / "ellipses.csv").size(), 3u);
}

}  // namespace
}  // namespace fvp
