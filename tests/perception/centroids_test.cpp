// Centroids of drawn discs: a fronto-parallel disc's points average to the
// back-projection of its centre pixel.
#include <gtest/gtest.h>

#include <fvp/perception/centroids.hpp>

#include "synthetic.hpp"

namespace fvp {
namespace {

struct Frame {
  cv::Mat disparity, mask;
};

Frame discFrame(const StereoCamera& camera) {
  const auto drawn = test::drawDiscs(
      camera, {{{100, 100}, 15, {255, 0, 0}, 0.35}, {{220, 140}, 20, {0, 0, 255}, 0.45}},
      {0, 255, 0}, 0.6);
  Frame frame{drawn.disparity, cv::Mat(drawn.disparity.size(), CV_16UC1, cv::Scalar(0))};
  frame.mask.setTo(1, drawn.truth[0]);
  frame.mask.setTo(2, drawn.truth[1]);
  return frame;
}

TEST(Centroids, DiscCentroidsAreBackProjectedCentres) {
  const StereoCamera camera = test::smallCamera();
  Frame frame = discFrame(camera);
  // Background depth leaking into the mask: a ring just outside disc 2 is
  // labelled 2 too; both the depth-edge and the depth-deviation tests must
  // keep it out.
  cv::Mat ring(frame.mask.size(), CV_8UC1, cv::Scalar(0));
  cv::circle(ring, {220, 140}, 23, 255, 3);
  frame.mask.setTo(2, ring);
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto centroids = detectionCentroids(frame.disparity, frame.mask, pose, camera);
  ASSERT_EQ(centroids.size(), 2u);
  EXPECT_EQ(centroids[0].detection, 1);
  EXPECT_EQ(centroids[1].detection, 2);
  EXPECT_LT((centroids[0].position - pose * camera.unproject(100, 100, 0.35)).norm(),
            1e-6);  // float disparity
  EXPECT_LT((centroids[1].position - pose * camera.unproject(220, 140, 0.45)).norm(), 1e-6);
  // Disc 1's rim pixels touch the background: depth edges, not averaged.
  const cv::Mat disc1 = frame.mask == 1;
  EXPECT_LT(centroids[0].points, cv::countNonZero(disc1));
  EXPECT_GT(centroids[0].points, cv::countNonZero(disc1) * 3 / 4);
}

TEST(Centroids, AttentionRegionKeepsOnlyPointsInside) {
  const StereoCamera camera = test::smallCamera();
  const Frame frame = discFrame(camera);
  CentroidOptions all;
  all.discontinuity_abs = -1;
  all.max_depth_deviation = -1;
  // A sphere that holds the right half of disc 1 and nothing of disc 2.
  AttentionRegion region;
  region.center = camera.unproject(100 + 40, 100, 0.35);
  region.radius = (camera.unproject(100, 100, 0.35) - region.center).norm();
  const auto centroids =
      detectionCentroids(frame.disparity, frame.mask, Pose::Identity(), camera, region, all);
  ASSERT_EQ(centroids.size(), 1u);
  // Brute force: mean of disc-1 points inside the sphere.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int v = 0; v < frame.mask.rows; ++v)
    for (int u = 0; u < frame.mask.cols; ++u) {
      if (frame.mask.at<uint16_t>(v, u) != 1) continue;
      const Eigen::Vector3d p = camera.unproject(u, v, 0.35);
      if (region.contains(p)) {
        sum += p;
        ++n;
      }
    }
  EXPECT_EQ(centroids[0].points, n);
  EXPECT_LT((centroids[0].position - sum / n).norm(), 1e-6);
  EXPECT_GT(centroids[0].position.x(), camera.unproject(100, 100, 0.35).x());
}

}  // namespace
}  // namespace fvp
