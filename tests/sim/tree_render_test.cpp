// Whole trees: every topology x foliage renders; high foliage hides fruitlets.
#include <gtest/gtest.h>

#include <fvp/sim/renderer.hpp>
#include <map>

#include "sim_test_support.hpp"

namespace fvp::sim {
namespace {

const Topology kTopologies[] = {Topology::Spindle, Topology::CentralLeader, Topology::BiAxis};
const Foliage kFoliages[] = {Foliage::Low, Foliage::Medium, Foliage::High};

std::map<int, int> pixelsPerFruitlet(const cv::Mat& instances) {
  std::map<int, int> count;
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u)
      if (const int id = instances.at<std::uint16_t>(v, u)) ++count[id - 1];
  return count;
}

TEST(SimTreeRender, EveryTopologyAndFoliageRendersWithTheTargetInView) {
  const StereoCamera camera = test::scaledCamera(0.25);
  for (Topology t : kTopologies)
    for (Foliage f : kFoliages) {
      SCOPED_TRACE(toString(t) + " / " + toString(f));
      const Scene scene = generateScene(t, f, 21);
      Rng rng(1);
      const StereoFrame frame =
          renderStereo(scene, camera, frontalView(scene, 0.35), RenderOptions{}, rng);
      ASSERT_EQ(frame.left.size(), cv::Size(360, 270));
      ASSERT_EQ(frame.right.size(), cv::Size(360, 270));
      const int hit = cv::countNonZero(frame.depth > 0);
      EXPECT_GT(hit, 360 * 270 / 10) << "mostly empty image";
      EXPECT_GT(cv::mean(frame.left)[1], 5.0);
      const auto pixels = pixelsPerFruitlet(frame.instances);
      int target_visible = 0;
      for (int id : scene.clusters[scene.target_cluster].fruitlets)
        target_visible += pixels.count(id) ? 1 : 0;
      EXPECT_GE(target_visible, 1);
    }
}

TEST(SimTreeRender, HighFoliagePartlyHidesTargetFruitletsFromTheFront) {
  const StereoCamera camera = test::scaledCamera(0.5);
  RenderOptions options;
  options.wind = false;
  options.noise = false;
  options.antialias = false;
  int hidden_total = 0;
  for (Topology t : kTopologies) {
    SCOPED_TRACE(toString(t));
    const Scene scene = generateScene(t, Foliage::High, 1);
    Scene bare = scene;
    bare.leaves.clear();
    const Pose pose = frontalView(scene, 0.35);
    Rng rng(1);
    const auto with_leaves =
        pixelsPerFruitlet(renderStereo(scene, camera, pose, options, rng).instances);
    const auto without =
        pixelsPerFruitlet(renderStereo(bare, camera, pose, options, rng).instances);
    int hidden = 0;
    for (int id : scene.clusters[scene.target_cluster].fruitlets) {
      const int free = without.count(id) ? without.at(id) : 0;
      const int seen = with_leaves.count(id) ? with_leaves.at(id) : 0;
      EXPECT_LE(seen, free);
      if (free > 0 && seen < 0.9 * free) ++hidden;
    }
    EXPECT_GE(hidden, 1) << "no target fruitlet is partly hidden by leaves";
    hidden_total += hidden;
  }
  EXPECT_GE(hidden_total, 3);
}

}  // namespace
}  // namespace fvp::sim
