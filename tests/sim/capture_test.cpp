// A rendered capture folder reads back through fvp::io.
#include <gtest/gtest.h>

#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/sim/capture.hpp>

#include "sim_test_support.hpp"

namespace fvp::sim {
namespace {

namespace fs = std::filesystem;

TEST(SimCapture, WritesAValidCaptureFolderWithTruth) {
  const fs::path root = fs::temp_directory_path() / "fvp_sim_capture_test";
  fs::remove_all(root);
  const Scene scene = generateScene(Topology::Spindle, Foliage::Low, 7);
  const StereoCamera camera = test::scaledCamera(0.2);
  const Pose front = frontalView(scene, 0.35);
  Pose side = frontalView(scene, 0.4);
  side.translation().x() += 0.05;
  CaptureOptions options;
  options.truth = true;
  options.preview = true;
  options.seed = 3;
  writeSimCapture(scene, camera, {front, side}, root, options);

  const CaptureFolder folder = CaptureFolder::open(root);
  folder.validate({Stream::Pose, Stream::LeftImage, Stream::RightImage});
  EXPECT_EQ(folder.frames(), (std::vector<FrameId>{0, 1}));
  EXPECT_NEAR(folder.camera().fx(), camera.fx(), 1e-9);
  EXPECT_NEAR(folder.camera().baseline(), 0.06, 1e-12);
  EXPECT_TRUE(folder.pose(1).isApprox(side, 1e-12));
  const GroundTruth truth = folder.groundTruth();
  EXPECT_EQ(truth.fruitlets.size(), scene.clusters[scene.target_cluster].fruitlets.size());
  ASSERT_TRUE(truth.tag.has_value());
  EXPECT_EQ(truth.tag->id, scene.tag.id);

  for (const char* stream :
       {"truth/depth/000001.tiff", "truth/disparity/000001.tiff", "truth/instances/000001.png",
        "preview/000000.png", "truth/instances.yaml", "truth/wind.yaml"})
    EXPECT_TRUE(fs::exists(root / stream)) << stream;
  const cv::Mat disparity = readDisparity(root / "truth/disparity/000000.tiff");
  const cv::Mat mask = readMask(root / "truth/instances/000000.png");
  EXPECT_EQ(disparity.size(), cv::Size(camera.width(), camera.height()));
  EXPECT_GT(cv::countNonZero(mask), 0);
  const YAML::Node legend = loadYamlFile(root / "truth/instances.yaml");
  EXPECT_EQ(legend["instances"].size(), scene.fruitlets.size());
  EXPECT_EQ(legend["instances"][0]["instance"].as<int>(), 1);
  const YAML::Node wind = loadYamlFile(root / "truth/wind.yaml");
  ASSERT_EQ(wind["frames"].size(), 2u);
  EXPECT_EQ(wind["frames"][1]["offsets"].size(), scene.clusters.size());
}

}  // namespace
}  // namespace fvp::sim
