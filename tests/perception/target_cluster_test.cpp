// Density-map clustering, sphere fitting and the whole target extraction on
// a drawn frame (tag rendered at a known pose, fruitlets as discs).
#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/perception/target_cluster.hpp>

#include "synthetic.hpp"
#include "tag_render.hpp"

namespace fvp {
namespace {

std::vector<Eigen::Vector3d> blob(const Eigen::Vector3d& centre, int n, double spread, Rng& rng) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    points.push_back(centre + spread * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                       rng.uniform(-1, 1)));
  return points;
}

TEST(DensityClusters, SeparatedBlobsGiveOneCentreEach) {
  Rng rng(3);
  const Eigen::Vector3d a(0.0, 0.0, 1.0), b(0.15, 0.02, 1.05);
  auto points = blob(a, 5, 0.012, rng);
  const auto more = blob(b, 4, 0.012, rng);
  points.insert(points.end(), more.begin(), more.end());
  const DensityClusters clusters = densityClusters(points);
  ASSERT_EQ(clusters.centres.size(), 2u);
  EXPECT_GE(clusters.peaks[0], clusters.peaks[1]);
  // The denser blob (5 points) is first; centres lie near the blob means.
  EXPECT_LT((clusters.centres[0] - a).norm(), 0.015);
  EXPECT_LT((clusters.centres[1] - b).norm(), 0.015);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(clusters.assignment[i], 0);
  for (int i = 5; i < 9; ++i) EXPECT_EQ(clusters.assignment[i], 1);
}

TEST(DensityClusters, SinglePointAndNarrowKernel) {
  const Eigen::Vector3d p(0.011, -0.3, 0.7);
  const DensityClusters one = densityClusters({p});
  ASSERT_EQ(one.centres.size(), 1u);
  EXPECT_LT((one.centres[0] - p).norm(), 0.004 * std::sqrt(3.0) / 2 + 1e-9);
  // Two points 3 cm apart: one maximum with sigma 2 cm (d < 2 sigma), two with 5 mm.
  const std::vector<Eigen::Vector3d> pair{{0, 0, 0}, {0.03, 0, 0}};
  EXPECT_EQ(densityClusters(pair).centres.size(), 1u);
  DensityOptions narrow;
  narrow.sigma = 0.005;
  narrow.resolution = 0.002;
  EXPECT_EQ(densityClusters(pair, narrow).centres.size(), 2u);
  EXPECT_TRUE(densityClusters({}).centres.empty());
}

TEST(AttentionSphere, DefaultGrownShrunkAndFloored) {
  const std::vector<Eigen::Vector3d> cluster{{0.01, 0, 0}, {-0.01, 0, 0}};
  // Nothing else near: the default radius around the mean.
  AttentionRegion r = fitAttentionSphere(cluster, {{1, 0, 0}});
  EXPECT_TRUE(r.center.isZero(1e-12));
  EXPECT_DOUBLE_EQ(r.radius, 0.06);
  // A wide cluster: grown to its farthest fruitlet plus the margin.
  r = fitAttentionSphere({{0.07, 0, 0}, {-0.07, 0, 0}}, {});
  EXPECT_DOUBLE_EQ(r.radius, 0.08);
  // Another cluster's fruitlet 5.5 cm away: shrunk to keep it 1 cm outside,
  // but the 5 cm floor wins.
  r = fitAttentionSphere(cluster, {{0, 0.055, 0}});
  EXPECT_DOUBLE_EQ(r.radius, 0.05);
  SphereOptions low_floor;
  low_floor.min_radius = 0.02;
  r = fitAttentionSphere(cluster, {{0, 0.055, 0}}, low_floor);
  EXPECT_DOUBLE_EQ(r.radius, 0.045);
  EXPECT_THROW(fitAttentionSphere({}, {}), std::exception);
}

struct DrawnScene {
  StereoCamera camera{700, 700, 399.5, 299.5, 800, 600, 0.06};
  cv::Mat left, disparity, mask;
  std::vector<Eigen::Vector3d> near_tag, far_from_tag;
  Pose tag_in_camera = Pose::Identity();
};

// Camera at the world origin looking along +z; a tag, a cluster of four
// fruitlets beside it and one of three 16 cm away.
DrawnScene drawScene(bool with_tag, bool with_near_cluster) {
  DrawnScene s;
  s.tag_in_camera.translation() = Eigen::Vector3d(-0.03, -0.05, 0.3);
  s.tag_in_camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d a(0.03, 0.01, 0.3), b(-0.12, 0.05, 0.31);
  if (with_near_cluster)
    s.near_tag = {a + Eigen::Vector3d(0.012, 0.01, 0.0), a + Eigen::Vector3d(-0.012, 0.01, 0.005),
                  a + Eigen::Vector3d(0.01, -0.012, -0.005),
                  a + Eigen::Vector3d(-0.01, -0.01, 0.0)};
  s.far_from_tag = {b + Eigen::Vector3d(0.012, 0.0, 0.0), b + Eigen::Vector3d(-0.01, 0.01, 0.004),
                    b + Eigen::Vector3d(0.0, -0.012, -0.004)};
  std::vector<test::Disc> discs;
  const cv::Vec3b colours[] = {{255, 100, 255}, {40, 40, 255}, {255, 140, 67}, {253, 39, 39}};
  int k = 0;
  for (const auto* set : {&s.near_tag, &s.far_from_tag})
    for (const auto& p : *set) {
      const Eigen::Vector2d px = s.camera.project(p);
      discs.push_back(
          {cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))),
           12, colours[k++ % 4], p.z()});
    }
  const test::SyntheticFrame frame = test::drawDiscs(s.camera, discs, {60, 140, 40}, 0.5);
  s.left = with_tag ? test::renderTag(s.camera, s.tag_in_camera, 5, 0.02795, frame.bgr) : frame.bgr;
  s.disparity = frame.disparity;
  s.mask = cv::Mat(frame.disparity.size(), CV_16UC1, cv::Scalar(0));
  for (std::size_t i = 0; i < frame.truth.size(); ++i)
    s.mask.setTo(static_cast<int>(i) + 1, frame.truth[i]);
  return s;
}

Eigen::Vector3d mean(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

TEST(TargetCluster, ChoosesTheClusterNearTheTag) {
  const DrawnScene s = drawScene(true, true);
  Pose camera_pose = Pose::Identity();
  camera_pose.translation() = Eigen::Vector3d(0.2, -0.4, 1.0);
  camera_pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  TargetOptions flat;  // flat discs: their centroids are not moved back to a centre
  flat.centroids.surface_to_centre = false;
  const TargetResult result = findTarget(s.left, s.disparity, s.mask, camera_pose, s.camera, flat);
  EXPECT_EQ(result.tag.id, 5);
  ASSERT_EQ(result.fruitlets.size(), 7u);
  ASSERT_EQ(result.clusters.centres.size(), 2u);
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(result.clusters.assignment[i] == result.target, i < 4) << "fruitlet " << i;
  // Flat discs: centroids are the fruitlet centres up to pixel rounding.
  EXPECT_LT((result.region.center - camera_pose * mean(s.near_tag)).norm(), 0.001);
  EXPECT_DOUBLE_EQ(result.region.radius, 0.06);
  ASSERT_TRUE(result.region.tag_pose.has_value());
  EXPECT_LT(
      (result.region.tag_pose->translation() - camera_pose * s.tag_in_camera.translation()).norm(),
      0.003);
  for (const auto& p : s.near_tag) EXPECT_TRUE(result.region.contains(camera_pose * p));
  for (const auto& p : s.far_from_tag) EXPECT_FALSE(result.region.contains(camera_pose * p));

  const AttentionRegion region =
      extractAttentionRegion(s.left, s.disparity, s.mask, camera_pose, s.camera, flat);
  EXPECT_TRUE(region.center.isApprox(result.region.center));
  const cv::Mat preview = drawTargetPreview(s.left, s.mask, camera_pose, s.camera, result);
  EXPECT_EQ(preview.size(), s.left.size());
  EXPECT_GT(cv::norm(preview, s.left, cv::NORM_L1), 0.0);
}

TEST(TargetCluster, FailsWithoutTagOrWithoutNearbyCluster) {
  const DrawnScene no_tag = drawScene(false, true);
  EXPECT_THROW(
      findTarget(no_tag.left, no_tag.disparity, no_tag.mask, Pose::Identity(), no_tag.camera),
      Error);
  const DrawnScene far_only = drawScene(true, false);
  TargetOptions options;
  options.max_tag_distance = 0.1;
  try {
    findTarget(far_only.left, far_only.disparity, far_only.mask, Pose::Identity(), far_only.camera,
               options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("near the tag"), std::string::npos) << e.what();
  }
  options.tag_id = 6;  // present tag has id 5
  EXPECT_THROW(findTarget(far_only.left, far_only.disparity, far_only.mask, Pose::Identity(),
                          far_only.camera, options),
               Error);
}

}  // namespace
}  // namespace fvp
