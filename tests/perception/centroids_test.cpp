// Centroids of drawn discs: a fronto-parallel disc's points average to the
// back-projection of its centre pixel. Centroids of ray-cast spheres: moved
// from the visible surface, they land on the sphere's centre.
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
  CentroidOptions plain;  // a flat disc has no depth: the plain mean
  plain.surface_to_centre = false;
  const auto centroids = detectionCentroids(frame.disparity, frame.mask, pose, camera, {}, plain);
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
  all.surface_to_centre = false;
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

// Spheres ray-cast on the field camera's pixel grid (background without
// disparity), the camera turned and moved: the visible points' mean lies
// ~2r/3 in front of the centre; moved back, the centroid is the centre.
TEST(Centroids, SphereCentroidsAreTheirCentres) {
  const StereoCamera camera = StereoCamera::fieldDefault();
  struct Sphere {
    Eigen::Vector3d centre;  // camera frame
    double radius;
  };
  const std::vector<Sphere> spheres = {
      {{0.0, 0.0, 0.30}, 0.0035}, {{0.05, -0.03, 0.35}, 0.005}, {{-0.06, 0.04, 0.45}, 0.007}};
  cv::Mat disparity(camera.height(), camera.width(), CV_32FC1, cv::Scalar(0));
  cv::Mat mask(camera.height(), camera.width(), CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < camera.height(); ++v)
    for (int u = 0; u < camera.width(); ++u) {
      const Eigen::Vector3d ray = camera.unproject(u, v, 1.0).normalized();
      for (std::size_t k = 0; k < spheres.size(); ++k) {
        // |t ray - c|^2 = r^2, nearest root.
        const double b = ray.dot(spheres[k].centre);
        const double disc =
            b * b - spheres[k].centre.squaredNorm() + std::pow(spheres[k].radius, 2);
        if (disc < 0) continue;
        const double depth = (b - std::sqrt(disc)) * ray.z();
        disparity.at<float>(v, u) = static_cast<float>(camera.disparityFromDepth(depth));
        mask.at<uint16_t>(v, u) = static_cast<uint16_t>(k + 1);
      }
    }
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(0.5, -0.4, 1.3);
  pose.linear() =
      Eigen::AngleAxisd(-1.2, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  CentroidOptions plain;
  plain.surface_to_centre = false;
  const auto surface = detectionCentroids(disparity, mask, pose, camera, {}, plain);
  const auto centres = detectionCentroids(disparity, mask, pose, camera);
  ASSERT_EQ(centres.size(), spheres.size());
  ASSERT_EQ(surface.size(), spheres.size());
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const Eigen::Vector3d truth = pose * spheres[k].centre;
    EXPECT_GT((surface[k].position - truth).norm(), 0.5 * spheres[k].radius) << "sphere " << k;
    EXPECT_LT((centres[k].position - truth).norm(), 0.05 * spheres[k].radius) << "sphere " << k;
  }
}

}  // namespace
}  // namespace fvp
