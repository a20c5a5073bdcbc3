#include <gtest/gtest.h>

#include <fvp/sizing/final_sizes.hpp>

namespace fvp {
namespace {

EllipseRow ellipse(int frame, int detection, double size_mm) {
  EllipseRow row;
  row.frame = frame;
  row.detection = detection;
  row.size_mm = size_mm;
  return row;
}

TEST(FinalSizes, LargestOrMedianViewAndMeanPosition) {
  const std::vector<AssociationRow> associations = {
      {0, 1, 0},  {1, 1, 0}, {2, 2, 0}, {3, 1, 0},  // fruitlet 0: four views, one unsized
      {0, 2, 1},  {1, 2, 1},                        // fruitlet 1
      {2, 1, -1},                                   // dropped
      {3, 2, 2}};                                   // fruitlet 2: no sized view
  const std::vector<Eigen::Vector3d> positions = {{0, 0, 0},     {0.002, 0, 0}, {0.004, 0, 0},
                                                  {0.006, 0, 0}, {0.1, 0, 0},   {0.1, 0.002, 0},
                                                  {1, 1, 1},     {2, 2, 2}};
  const std::vector<EllipseRow> ellipses = {ellipse(0, 1, 9.0),  ellipse(1, 1, 10.5),
                                            ellipse(2, 2, 9.8),  ellipse(0, 2, 12.0),
                                            ellipse(1, 2, 11.0), ellipse(2, 1, 30.0)};
  const std::vector<SizeRow> largest = finalSizes(associations, positions, ellipses);
  ASSERT_EQ(largest.size(), 2u);
  EXPECT_EQ(largest[0].fruitlet, 0);
  EXPECT_DOUBLE_EQ(largest[0].size_mm, 10.5);
  EXPECT_EQ(largest[0].views, 3);
  EXPECT_EQ(largest[0].frame, 1);
  EXPECT_EQ(largest[0].detection, 1);
  EXPECT_TRUE(largest[0].position.isApprox(Eigen::Vector3d(0.003, 0, 0)));  // all 4 associated
  EXPECT_DOUBLE_EQ(largest[1].size_mm, 12.0);
  EXPECT_TRUE(largest[1].position.isApprox(Eigen::Vector3d(0.1, 0.001, 0)));

  const std::vector<SizeRow> median =
      finalSizes(associations, positions, ellipses, {SizeAggregate::Median});
  EXPECT_DOUBLE_EQ(median[0].size_mm, 9.8);  // of 9.0, 9.8, 10.5
  EXPECT_EQ(median[0].frame, 2);
  EXPECT_DOUBLE_EQ(median[1].size_mm, 12.0);  // upper median of two
}

TEST(FinalSizes, OnlyViewsThatFillTheirEllipseSetTheSize) {
  // Fruitlet 0: a merged mask (fill 0.6) is the largest view; fruitlet 1 is
  // never seen whole.
  const std::vector<AssociationRow> associations = {
      {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {0, 2, 1}, {1, 2, 1}};
  const std::vector<Eigen::Vector3d> positions(associations.size(), Eigen::Vector3d::Zero());
  std::vector<EllipseRow> ellipses = {ellipse(0, 1, 10.0), ellipse(1, 1, 13.0), ellipse(2, 1, 10.2),
                                      ellipse(0, 2, 6.0), ellipse(1, 2, 7.0)};
  ellipses[0].fill = 1.01;
  ellipses[1].fill = 0.6;
  ellipses[2].fill = 0.95;
  ellipses[3].fill = 0.55;
  ellipses[4].fill = 0.89;
  const std::vector<SizeRow> sizes = finalSizes(associations, positions, ellipses);
  ASSERT_EQ(sizes.size(), 1u);
  EXPECT_EQ(sizes[0].fruitlet, 0);
  EXPECT_DOUBLE_EQ(sizes[0].size_mm, 10.2);
  EXPECT_EQ(sizes[0].frame, 2);
  FinalSizeOptions off;
  off.min_fill = 0;
  off.outlier_mads = 0;  // the merged 13 mm view would be an outlier of the other two
  const std::vector<SizeRow> ungated = finalSizes(associations, positions, ellipses, off);
  ASSERT_EQ(ungated.size(), 2u);
  EXPECT_DOUBLE_EQ(ungated[0].size_mm, 13.0);
  EXPECT_DOUBLE_EQ(ungated[1].size_mm, 7.0);
}

// A sliver of a fruitlet cut by a straight occluding edge fills its ellipse
// but is much flatter than a fruitlet: it does not set a size, whole views do.
TEST(FinalSizes, FlatSliversDoNotSetTheSize) {
  const auto view = [](int frame, int detection, double size_mm, double major, double minor) {
    EllipseRow row = ellipse(frame, detection, size_mm);
    row.major_px = major;
    row.minor_px = minor;
    return row;
  };
  const std::vector<AssociationRow> associations = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0},
                                                    {0, 2, 1}, {1, 2, 1}, {2, 2, 1}};
  const std::vector<Eigen::Vector3d> positions(associations.size(), Eigen::Vector3d::Zero());
  const std::vector<EllipseRow> ellipses = {
      view(0, 1, 9.2, 40, 38), view(1, 1, 9.3, 42, 37),  // whole views (0.95, 0.88)
      view(2, 1, 9.9, 50, 30),                           // flat, oversized: not the largest
      view(0, 2, 5.3, 36, 23), view(1, 2, 4.0, 35, 17),  // fruitlet 1: only slivers
      view(2, 2, 3.1, 30, 13)};
  const std::vector<SizeRow> sizes = finalSizes(associations, positions, ellipses);
  ASSERT_EQ(sizes.size(), 1u);
  EXPECT_EQ(sizes[0].fruitlet, 0);
  EXPECT_DOUBLE_EQ(sizes[0].size_mm, 9.3);
  FinalSizeOptions off;
  off.min_aspect = 0;
  off.outlier_mads = 0;  // 9.9 mm would be an outlier of the two whole views
  const std::vector<SizeRow> ungated = finalSizes(associations, positions, ellipses, off);
  ASSERT_EQ(ungated.size(), 2u);
  EXPECT_DOUBLE_EQ(ungated[0].size_mm, 9.9);
  EXPECT_DOUBLE_EQ(ungated[1].size_mm, 5.3);
}

}  // namespace
}  // namespace fvp

namespace fvp {
namespace {

// The largest of n views scattered about the truth with standard deviation
// s is off by s sqrt(E[max^2]) of n standard normals: for three,
// E[max^2] = 1 + sqrt(3) / (2 pi) (the order statistics of the normal); for
// two, 1. The median view's is the views' standard deviation.
TEST(FinalSizes, StandardErrorOfTheLargestViewFromTheViewsSpread) {
  const std::vector<AssociationRow> associations = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0},
                                                    {0, 2, 1}, {1, 2, 1}, {0, 3, 2}};
  const std::vector<Eigen::Vector3d> positions(associations.size(), Eigen::Vector3d::Zero());
  std::vector<EllipseRow> ellipses = {ellipse(0, 1, 9.9), ellipse(1, 1, 10.0), ellipse(2, 1, 10.1),
                                      ellipse(0, 2, 8.0), ellipse(1, 2, 8.2),  ellipse(0, 3, 7.0)};
  ellipses[5].partial_se_mm = 0.07;  // one whole view: its fit's error
  const std::vector<SizeRow> sizes = finalSizes(associations, positions, ellipses);
  ASSERT_EQ(sizes.size(), 3u);
  EXPECT_NEAR(sizes[0].se_mm, 0.1 * std::sqrt(1 + std::sqrt(3.0) / (2 * M_PI)), 1e-4);
  EXPECT_NEAR(sizes[1].se_mm, 0.1 * std::sqrt(2.0), 1e-4);  // sd of 8.0, 8.2
  EXPECT_DOUBLE_EQ(sizes[2].se_mm, 0.07);
  const std::vector<SizeRow> median =
      finalSizes(associations, positions, ellipses, {SizeAggregate::Median});
  EXPECT_NEAR(median[0].se_mm, 0.1, 1e-9);
}

}  // namespace
}  // namespace fvp
