// SGBM on a textured pair made by shifting one image by a known disparity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/perception/disparity.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {
namespace {

// A band-limited random texture, wider than the images cut from it.
cv::Mat texture(int width, int height, std::uint64_t seed) {
  Rng rng(seed);
  cv::Mat noise(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) noise.at<float>(v, u) = static_cast<float>(rng.uniform(0, 255));
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.2);
  cv::normalize(noise, noise, 10, 245, cv::NORM_MINMAX);
  return noise;
}

struct Pair {
  cv::Mat left, right;
};

// The left image sees the texture at columns [0, w); the right one sees the
// same scene point (left column u) at column u - d, i.e. right(u) = tex(u + d).
Pair shiftedPair(double d, int width = 256, int height = 96) {
  const cv::Mat tex = texture(width + 80, height, 7);
  cv::Mat map_x(height, width, CV_32FC1), map_y(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      map_x.at<float>(v, u) = static_cast<float>(u + d);
      map_y.at<float>(v, u) = static_cast<float>(v);
    }
  Pair pair;
  cv::Mat right;
  cv::remap(tex, right, map_x, map_y, cv::INTER_CUBIC);
  tex(cv::Rect(0, 0, width, height)).convertTo(pair.left, CV_8U);
  right.convertTo(pair.right, CV_8U);
  return pair;
}

struct ErrorStats {
  double valid_fraction, median_abs_error;
};

ErrorStats evaluate(const cv::Mat& disparity, double truth, int first_column) {
  std::vector<double> errors;
  int total = 0;
  for (int v = 4; v < disparity.rows - 4; ++v)
    for (int u = first_column; u < disparity.cols - 4; ++u) {
      ++total;
      const float d = disparity.at<float>(v, u);
      if (d > 0) errors.push_back(std::abs(d - truth));
    }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return {static_cast<double>(errors.size()) / total, errors[errors.size() / 2]};
}

TEST(Disparity, RecoversIntegerAndFractionalShifts) {
  SgbmOptions options;
  options.num_disparities = 64;
  for (double d : {37.0, 23.5, 12.25}) {
    const Pair pair = shiftedPair(d);
    const cv::Mat disparity = computeDisparity(pair.left, pair.right, options);
    ASSERT_EQ(disparity.type(), CV_32FC1);
    const ErrorStats stats = evaluate(disparity, d, options.num_disparities);
    EXPECT_GT(stats.valid_fraction, 0.9) << "d = " << d;
    EXPECT_LT(stats.median_abs_error, 0.3) << "d = " << d;
    // Padding: columns left of num_disparities match too, where d <= u.
    const ErrorStats band = evaluate(disparity.colRange(0, options.num_disparities), d,
                                     static_cast<int>(std::ceil(d)) + 4);
    EXPECT_GT(band.valid_fraction, 0.8) << "d = " << d;
    EXPECT_LT(band.median_abs_error, 0.3) << "d = " << d;
  }
  // Without padding, columns without a full search range are invalid, i.e. 0.
  options.pad_left = false;
  const Pair pair = shiftedPair(37.0);
  const cv::Mat unpadded = computeDisparity(pair.left, pair.right, options);
  EXPECT_EQ(cv::countNonZero(unpadded.colRange(0, options.num_disparities - 2)), 0);
  EXPECT_LT(evaluate(unpadded, 37.0, options.num_disparities).median_abs_error, 0.3);
}

TEST(Disparity, MinimumDisparityShiftsTheRangeAndModesWork) {
  const Pair pair = shiftedPair(37.0);
  const cv::Mat original = pair.left.clone();
  SgbmOptions options;
  options.min_disparity = 24;
  options.num_disparities = 32;
  for (auto mode : {SgbmOptions::Mode::Sgbm, SgbmOptions::Mode::Hh, SgbmOptions::Mode::Sgbm3Way}) {
    options.mode = mode;
    const cv::Mat disparity = computeDisparity(pair.left, pair.right, options);
    const ErrorStats stats = evaluate(disparity, 37.0, 56);
    EXPECT_GT(stats.valid_fraction, 0.9) << "mode " << static_cast<int>(mode);
    EXPECT_LT(stats.median_abs_error, 0.3) << "mode " << static_cast<int>(mode);
    double lo = 0;
    cv::minMaxLoc(disparity, &lo, nullptr, nullptr, nullptr, disparity > 0);
    EXPECT_GE(lo, 24.0);
  }
  EXPECT_EQ(cv::norm(original, pair.left, cv::NORM_INF), 0.0);  // inputs untouched
}

TEST(Disparity, DarkPixelsAreInvalidAndRangeFollowsCamera) {
  Pair pair = shiftedPair(30.0);
  pair.left(cv::Rect(150, 30, 40, 30)).setTo(cv::Scalar(4));
  pair.right(cv::Rect(120, 30, 40, 30)).setTo(cv::Scalar(4));
  SgbmOptions options;
  options.num_disparities = 64;
  const cv::Mat disparity = computeDisparity(pair.left, pair.right, options);
  EXPECT_EQ(cv::countNonZero(disparity(cv::Rect(154, 34, 32, 22))), 0);
  EXPECT_GT(cv::countNonZero(disparity(cv::Rect(200, 30, 40, 30))), 1000);
  // Field camera: fx * b = 104.4 px m, so 1 m is disparity 104.4.
  EXPECT_EQ(sgbmOptionsFor(StereoCamera::fieldDefault()).min_disparity, 104);
  EXPECT_EQ(sgbmOptionsFor(StereoCamera::fieldDefault(), 0.5).min_disparity, 208);
}

TEST(Disparity, RejectsBadSettings) {
  const Pair pair = shiftedPair(10.0, 64, 32);
  SgbmOptions options;
  options.num_disparities = 20;
  EXPECT_THROW(computeDisparity(pair.left, pair.right, options), std::exception);
  options.num_disparities = 16;
  options.block_size = 4;
  EXPECT_THROW(computeDisparity(pair.left, pair.right, options), std::exception);
  EXPECT_THROW(computeDisparity(pair.left, cv::Mat(), SgbmOptions{}), std::exception);
  EXPECT_EQ(sgbmModeFromName("3way"), SgbmOptions::Mode::Sgbm3Way);
  EXPECT_THROW(sgbmModeFromName("bm"), std::exception);
}

}  // namespace
}  // namespace fvp
