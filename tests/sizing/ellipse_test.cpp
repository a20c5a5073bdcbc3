#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/sizing/ellipse.hpp>

namespace fvp {
namespace {

// A filled ellipse rasterised by pixel centres (a pixel belongs to the shape
// when its centre is inside), as a renderer does.
cv::Mat renderEllipse(cv::Size size, cv::Point2d centre, double semi_a, double semi_b,
                      double angle_rad, int label, cv::Mat labels = cv::Mat()) {
  if (labels.empty()) labels = cv::Mat::zeros(size, CV_16UC1);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  for (int row = 0; row < size.height; ++row)
    for (int col = 0; col < size.width; ++col) {
      const double dx = col - centre.x, dy = row - centre.y;
      const double u = c * dx + s * dy, v = -s * dx + c * dy;
      if ((u / semi_a) * (u / semi_a) + (v / semi_b) * (v / semi_b) <= 1.0)
        labels.at<std::uint16_t>(row, col) = static_cast<std::uint16_t>(label);
    }
  return labels;
}

TEST(Ellipse, DiscOfKnownDiameterAtKnownDisparityIsSizedWithinOnePercent) {
  const StereoCamera camera = StereoCamera::fieldDefault();
  for (double diameter_mm : {7.0, 10.0, 14.0}) {
    for (double depth : {0.3, 0.35, 0.45, 0.55}) {  // 22-81 px across
      const double radius_px = camera.fx() * diameter_mm / 2000.0 / depth;
      const cv::Mat labels = renderEllipse({200, 160}, {97.3, 81.6}, radius_px, radius_px, 0, 3);
      const cv::Mat disparity(labels.size(), CV_32FC1,
                              cv::Scalar(camera.disparityFromDepth(depth)));
      for (DisparityStatistic statistic :
           {DisparityStatistic::Median, DisparityStatistic::Maximum}) {
        EllipseOptions options;
        options.disparity = statistic;
        const auto row = fitDetectionEllipse(labels, disparity, 3, camera.baseline(), options);
        ASSERT_TRUE(row);
        EXPECT_NEAR(row->size_mm, diameter_mm, 0.01 * diameter_mm)
            << diameter_mm << " mm at " << depth << " m (" << 2 * radius_px << " px)";
        EXPECT_NEAR(row->cx, 97.3, 0.3);
        EXPECT_NEAR(row->cy, 81.6, 0.3);
        EXPECT_EQ(row->detection, 3);
        EXPECT_FLOAT_EQ(row->disparity_px, camera.disparityFromDepth(depth));
      }
    }
  }
}

TEST(Ellipse, SmallDiscsOverSubpixelPositionsAreWithinOnePercent) {
  // A 7 mm disc at 0.45 m (27 px across) at 25 sub-pixel centres; without
  // the edge correction the pixel-centre hull sizes it 1-1.5 % small.
  const StereoCamera camera = StereoCamera::fieldDefault();
  const double radius_px = camera.fx() * 0.0035 / 0.45;
  const cv::Mat disparity(80, 80, CV_32FC1, cv::Scalar(camera.disparityFromDepth(0.45)));
  EllipseOptions uncorrected;
  uncorrected.edge_px = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const cv::Mat labels =
          renderEllipse({80, 80}, {40 + 0.2 * i, 39 + 0.2 * j}, radius_px, radius_px, 0, 1);
      const auto row = fitDetectionEllipse(labels, disparity, 1, camera.baseline());
      ASSERT_TRUE(row);
      EXPECT_NEAR(row->size_mm, 7.0, 0.07);
      EXPECT_LT(fitDetectionEllipse(labels, disparity, 1, camera.baseline(), uncorrected)->size_mm,
                7.0);
    }
}

TEST(Ellipse, RotatedEllipseAxesAndAngle) {
  const double pi = std::acos(-1.0);
  const cv::Mat labels = renderEllipse({200, 200}, {100, 100}, 40, 22, 30 * pi / 180, 5);
  const cv::Mat disparity(labels.size(), CV_32FC1, cv::Scalar(50.0f));
  const auto row = fitDetectionEllipse(labels, disparity, 5, 0.06);
  ASSERT_TRUE(row);
  EXPECT_NEAR(row->major_px, 80, 0.8);
  EXPECT_NEAR(row->minor_px, 44, 0.8);
  EXPECT_NEAR(row->angle_deg, 30, 1.0);
  EXPECT_NEAR(row->size_mm, 1000 * 0.06 * row->minor_px / 50, 1e-9);
}

TEST(Ellipse, DisparityStatisticsOfTheMask) {
  cv::Mat labels = cv::Mat::zeros(4, 4, CV_16UC1);
  cv::Mat disparity = cv::Mat::zeros(4, 4, CV_32FC1);
  const float values[] = {10, 20, 30, 40, 0, std::nanf("")};  // last two invalid
  for (int i = 0; i < 6; ++i) {
    labels.at<std::uint16_t>(i / 4, i % 4) = 2;
    disparity.at<float>(i / 4, i % 4) = values[i];
  }
  disparity.at<float>(3, 3) = 99;  // background, not counted
  EXPECT_DOUBLE_EQ(maskDisparity(labels, disparity, 2, DisparityStatistic::Median), 25);
  EXPECT_DOUBLE_EQ(maskDisparity(labels, disparity, 2, DisparityStatistic::Maximum), 40);
  EXPECT_DOUBLE_EQ(maskDisparity(labels, disparity, 7, DisparityStatistic::Median), 0);
}

TEST(Ellipse, UnsizeableMasksGiveNothing) {
  const cv::Mat labels = renderEllipse({60, 60}, {30, 30}, 10, 10, 0, 1);
  const cv::Mat no_disparity = cv::Mat::zeros(labels.size(), CV_32FC1);
  EXPECT_FALSE(fitDetectionEllipse(labels, no_disparity, 1, 0.06));
  const cv::Mat disparity(labels.size(), CV_32FC1, cv::Scalar(80.0f));
  EXPECT_FALSE(fitDetectionEllipse(labels, disparity, 2, 0.06));  // absent label
  cv::Mat tiny = cv::Mat::zeros(60, 60, CV_16UC1);
  tiny(cv::Rect(10, 10, 2, 2)).setTo(1);
  EXPECT_FALSE(fitDetectionEllipse(tiny, disparity, 1, 0.06));  // 4 px < 5
  EXPECT_THROW(fitDetectionEllipse(labels, disparity, 1, 0.0), Error);
  EXPECT_THROW(fitDetectionEllipse(labels, cv::Mat::zeros(5, 5, CV_32FC1), 1, 0.06), Error);
}

TEST(Ellipse, MaskTouchingTheImageBorder) {
  const cv::Mat labels = renderEllipse({50, 50}, {0, 25}, 12, 12, 0, 1);  // half a disc
  const cv::Mat disparity(labels.size(), CV_32FC1, cv::Scalar(80.0f));
  const auto row = fitDetectionEllipse(labels, disparity, 1, 0.06);
  ASSERT_TRUE(row);
  EXPECT_GT(row->minor_px, 5);
}

}  // namespace
}  // namespace fvp
