#include <gtest/gtest.h>

#include <cmath>
#include <fvp/perception/palette.hpp>
#include <fvp/perception/segmentation.hpp>

namespace fvp {
namespace {

TEST(Palette, HsvOfPrimaries) {
  const Hsv red = rgbToHsv(255, 0, 0), green = rgbToHsv(0, 255, 0), blue = rgbToHsv(0, 0, 255);
  EXPECT_DOUBLE_EQ(red.h, 0.0);
  EXPECT_NEAR(green.h, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(blue.h, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(red.s, 1.0);
  EXPECT_DOUBLE_EQ(red.v, 1.0);
  const Hsv grey = rgbToHsv(128, 128, 128);
  EXPECT_DOUBLE_EQ(grey.s, 0.0);
  EXPECT_NEAR(grey.v, 128.0 / 255.0, 1e-12);
  const Hsv magenta = rgbToHsv(255, 0, 255);
  EXPECT_NEAR(magenta.h, 5.0 / 6.0, 1e-12);
}

TEST(Palette, DistanceWrapsHue) {
  EXPECT_NEAR(hsvDistance({0.95, 1, 1}, {0.05, 1, 1}), 0.1, 1e-12);
  EXPECT_NEAR(hsvDistance({0.0, 1, 1}, {0.5, 1, 1}), 0.5, 1e-12);
  EXPECT_NEAR(hsvDistance({0.2, 0.5, 0.5}, {0.2, 0.8, 0.1}), 0.5, 1e-12);
  EXPECT_NEAR(hsvDistance({0.2, 0.5, 0.5}, {0.2, 0.8, 0.1}, 0.25), std::hypot(0.3, 0.1), 1e-12);
}

TEST(Palette, ClassifiesPaletteColoursAndRejectsOthers) {
  const auto& palette = fruitletPalette();
  cv::Mat image(1, 10, CV_8UC3);
  for (int i = 0; i < 6; ++i)
    image.at<cv::Vec3b>(0, i) = cv::Vec3b(palette[i].rgb[2], palette[i].rgb[1], palette[i].rgb[0]);
  image.at<cv::Vec3b>(0, 6) = cv::Vec3b(40, 140, 60);    // leaf green (BGR)
  image.at<cv::Vec3b>(0, 7) = cv::Vec3b(255, 255, 255);  // white
  image.at<cv::Vec3b>(0, 8) = cv::Vec3b(40, 70, 100);    // bark brown
  // Purple 10% darker: distance 0.1 in value only.
  image.at<cv::Vec3b>(0, 9) = cv::Vec3b(230, 90, 230);
  const cv::Mat classes = classifyPalette(image, 0.15);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(classes.at<uint8_t>(0, i), i) << palette[i].name;
  EXPECT_EQ(classes.at<uint8_t>(0, 6), 255);
  EXPECT_EQ(classes.at<uint8_t>(0, 7), 255);
  EXPECT_EQ(classes.at<uint8_t>(0, 8), 255);
  EXPECT_EQ(classes.at<uint8_t>(0, 9), 0);
  EXPECT_EQ(paletteIndex("teal"), 5);
  // Value weighted by 0.25: half-dark red is red, bark still nothing.
  cv::Mat shaded(1, 2, CV_8UC3);
  shaded.at<cv::Vec3b>(0, 0) = cv::Vec3b(20, 20, 126);
  shaded.at<cv::Vec3b>(0, 1) = cv::Vec3b(40, 70, 100);
  const cv::Mat weighted = classifyPalette(shaded, 0.15, 0.25);
  EXPECT_EQ(weighted.at<uint8_t>(0, 0), 3);
  EXPECT_EQ(weighted.at<uint8_t>(0, 1), 255);
  EXPECT_EQ(classifyPalette(shaded, 0.15, 1.0).at<uint8_t>(0, 0), 255);
  EXPECT_EQ(paletteIndex("green"), -1);
}

}  // namespace
}  // namespace fvp
