// Centroid lifting against hand-computed means: world pose, invalid
// pixels, 8-bit masks, the Attention Region and bad images.
#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/perception/centroids.hpp>

namespace fvp {
namespace {

// Flat patches have no depth to move through: the plain mean of their points.
CentroidOptions plainMean() {
  CentroidOptions options;
  options.surface_to_centre = false;
  return options;
}

// A fronto-parallel square patch at depth z: its centroid is the unprojected
// centre of the patch's pixels, moved by the pose.
TEST(CentroidLifting, MeanOfValidPointsInTheWorldFrame) {
  const StereoCamera camera(500, 500, 50, 40, 100, 80, 0.06);
  const double depth = 0.4;
  cv::Mat labels = cv::Mat::zeros(80, 100, CV_16UC1);
  cv::Mat disparity = cv::Mat::zeros(80, 100, CV_32FC1);
  labels(cv::Rect(20, 10, 11, 5)).setTo(1);  // columns 20..30, rows 10..14
  disparity.setTo(camera.disparityFromDepth(depth));
  labels(cv::Rect(60, 50, 4, 4)).setTo(2);
  disparity(cv::Rect(60, 50, 4, 4)).setTo(0);   // detection 2: no valid disparity
  disparity.at<float>(14, 30) = std::nanf("");  // one invalid pixel of detection 1

  Pose pose = Pose::Identity();
  pose.translate(Eigen::Vector3d(1, 2, 3));
  pose.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const auto centroids = detectionCentroids(disparity, labels, pose, camera, {}, plainMean());
  ASSERT_EQ(centroids.size(), 1u);
  EXPECT_EQ(centroids[0].detection, 1);
  EXPECT_EQ(centroids[0].points, 54);
  // Mean pixel of the 54 valid pixels: 55 pixels minus (30, 14).
  const double u = (25.0 * 55 - 30) / 54, v = (12.0 * 55 - 14) / 54;
  const Eigen::Vector3d expected = pose * camera.unproject(u, v, depth);
  EXPECT_LT((centroids[0].position - expected).norm(), 1e-9);
}

TEST(CentroidLifting, AttentionRegionKeepsOnlyInsidePoints) {
  const StereoCamera camera(500, 500, 50, 40, 100, 80, 0.06);
  cv::Mat labels = cv::Mat::zeros(80, 100, CV_8UC1);
  cv::Mat disparity(80, 100, CV_32FC1, cv::Scalar(camera.disparityFromDepth(0.5)));
  labels(cv::Rect(10, 40, 80, 1)).setTo(4);  // a row of pixels, x from -0.04 to +0.039 m
  AttentionRegion region;
  region.center = {0.02, 0, 0.5};
  region.radius = 0.0101;
  const auto centroids =
      detectionCentroids(disparity, labels, Pose::Identity(), camera, region, plainMean());
  ASSERT_EQ(centroids.size(), 1u);
  // x = (col - 50) * 0.5 / 500 in [0.0099, 0.0301]: columns 60..80 (21 pixels).
  EXPECT_EQ(centroids[0].points, 21);
  EXPECT_NEAR(centroids[0].position.x(), 0.02, 1e-12);
  region.center = {1, 1, 1};
  EXPECT_TRUE(
      detectionCentroids(disparity, labels, Pose::Identity(), camera, region, plainMean()).empty());
}

TEST(CentroidLifting, RejectsMismatchedImages) {
  const StereoCamera camera = StereoCamera::fieldDefault();
  EXPECT_THROW(detectionCentroids(cv::Mat::zeros(4, 4, CV_32FC1), cv::Mat::zeros(5, 4, CV_16UC1),
                                  Pose::Identity(), camera),
               Error);
  EXPECT_THROW(detectionCentroids(cv::Mat::zeros(4, 4, CV_64FC1), cv::Mat::zeros(4, 4, CV_16UC1),
                                  Pose::Identity(), camera),
               Error);
  EXPECT_THROW(detectionCentroids(cv::Mat::zeros(4, 4, CV_32FC1), cv::Mat::zeros(5, 4, CV_8UC1),
                                  Pose::Identity(), camera),
               Error);
}

}  // namespace
}  // namespace fvp
