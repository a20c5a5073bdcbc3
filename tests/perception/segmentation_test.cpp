// Segmentation on drawn discs whose true masks are known exactly.
#include <gtest/gtest.h>

#include <fvp/perception/segmentation.hpp>

#include "synthetic.hpp"

namespace fvp {
namespace {

const cv::Vec3b kPurple(255, 100, 255), kRed(253, 39, 39), kYellow(255, 255, 41);
const cv::Vec3b kLeaf(60, 140, 40);

double bestIou(const cv::Mat& labels, const cv::Mat& truth, int* best_label = nullptr) {
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  double best = 0;
  for (int k = 1; k <= static_cast<int>(max_label); ++k) {
    const cv::Mat instance = labels == k;
    const double score = test::iou(instance, truth);
    if (score > best) {
      best = score;
      if (best_label) *best_label = k;
    }
  }
  return best;
}

TEST(Segmentation, SplitsSameColourByDepthAndDropsSmallMasks) {
  const StereoCamera camera = test::smallCamera();
  // A and B: purple, touching in the image but 10 cm apart in depth.
  const std::vector<test::Disc> discs{{{80, 120}, 20, kPurple, 0.35},
                                      {{121, 120}, 20, kPurple, 0.45},
                                      {{230, 100}, 25, kRed, 0.40},
                                      {{250, 200}, 4, kYellow, 0.40}};
  test::SyntheticFrame frame = test::drawDiscs(camera, discs, kLeaf, 0.6);
  // A hole without disparity inside the red disc, deeper than the growth
  // reaches, still belongs to it.
  frame.disparity(cv::Rect(222, 92, 16, 16)).setTo(0.0f);

  const cv::Mat labels = segmentFruitlets(frame.bgr, frame.disparity, camera);
  ASSERT_EQ(labels.type(), CV_16UC1);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  EXPECT_EQ(max_label, 3);  // A, B, C; the 4 px yellow disc (~50 px) is dropped
  int label_a = 0, label_b = 0, label_c = 0;
  EXPECT_GT(bestIou(labels, frame.truth[0], &label_a), 0.97);
  EXPECT_GT(bestIou(labels, frame.truth[1], &label_b), 0.97);
  EXPECT_GT(bestIou(labels, frame.truth[2], &label_c), 0.999);
  EXPECT_NE(label_a, label_b);
  EXPECT_EQ(cv::countNonZero(labels(cv::Rect(222, 92, 16, 16)) == label_c), 256);
  EXPECT_EQ(cv::countNonZero((labels > 0) & frame.truth[3]), 0);
}

TEST(Segmentation, SameColourSameDepthIsOneInstance) {
  const StereoCamera camera = test::smallCamera();
  const std::vector<test::Disc> discs{{{100, 120}, 20, kPurple, 0.40},
                                      {{135, 120}, 20, kPurple, 0.40}};  // overlapping
  const test::SyntheticFrame frame = test::drawDiscs(camera, discs, kLeaf, 0.6);
  const cv::Mat labels = segmentFruitlets(frame.bgr, frame.disparity, camera);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  EXPECT_EQ(max_label, 1);
  EXPECT_EQ(cv::countNonZero(labels), cv::countNonZero(frame.truth[0] | frame.truth[1]));
}

TEST(Segmentation, AFruitletDoesNotAbsorbOneOfItsColourWithoutDisparity) {
  const StereoCamera camera = test::smallCamera();
  // B (drawn first) is partly hidden by A, and its visible part has no
  // disparity (e.g. SGBM found no match there).
  const std::vector<test::Disc> discs{{{125, 130}, 20, kPurple, 0.40},
                                      {{100, 120}, 20, kPurple, 0.35}};
  test::SyntheticFrame frame = test::drawDiscs(camera, discs, kLeaf, 0.6);
  const cv::Mat& b = frame.truth[0];
  const cv::Mat& a = frame.truth[1];
  frame.disparity.setTo(0.0f, b);
  const cv::Mat labels = segmentFruitlets(frame.bgr, frame.disparity, camera);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  EXPECT_EQ(max_label, 2);
  EXPECT_GT(bestIou(labels, a), 0.95);  // A grows max_growth_px into B
  EXPECT_GT(bestIou(labels, b), 0.9);
}

TEST(Segmentation, RegionsWithoutDisparityBecomeComponents) {
  const StereoCamera camera = test::smallCamera();
  const std::vector<test::Disc> discs{{{80, 120}, 20, kPurple, 0.35},
                                      {{200, 120}, 20, kPurple, 0.35}};
  test::SyntheticFrame frame = test::drawDiscs(camera, discs, kLeaf, 0.6);
  frame.disparity.setTo(0.0f);  // e.g. closer than the SGBM range
  const cv::Mat labels = segmentFruitlets(frame.bgr, frame.disparity, camera);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  EXPECT_EQ(max_label, 2);
  EXPECT_DOUBLE_EQ(bestIou(labels, frame.truth[0]), 1.0);
  EXPECT_DOUBLE_EQ(bestIou(labels, frame.truth[1]), 1.0);
}

TEST(Segmentation, NothingWithoutPaletteColours) {
  const StereoCamera camera = test::smallCamera();
  const test::SyntheticFrame frame = test::drawDiscs(camera, {}, kLeaf, 0.5);
  EXPECT_EQ(cv::countNonZero(segmentFruitlets(frame.bgr, frame.disparity, camera)), 0);
  EXPECT_THROW(segmentFruitlets(frame.bgr, cv::Mat(), camera), std::exception);
}

}  // namespace
}  // namespace fvp
