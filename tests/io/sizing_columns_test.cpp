#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/io/tables.hpp>

#include "io_test_support.hpp"

namespace fvp {
namespace {

using test::scratchDir;

// sizes.csv and ellipses.csv gained columns (partial, se_mm; partial_mm,
// partial_se_mm): they round-trip, NaN included, and files written before
// them still read, as whole sizes without a standard error.
TEST(SizingColumns, NewColumnsRoundTripAndOldFilesStillRead) {
  const auto dir = scratchDir("sizing_columns");
  SizeRow partial{3, 7.5, 2, 1, 4, {0.1, 0.2, 0.3}};
  partial.partial = true;
  partial.se_mm = 0.25;
  const SizeRow unknown_error{4, 9.0, 5, 2, 1, {0, 0, 0}};
  writeSizes(dir / "sizes.csv", {partial, unknown_error});
  const auto sizes = readSizes(dir / "sizes.csv");
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_TRUE(sizes[0].partial);
  EXPECT_EQ(sizes[0].se_mm, 0.25);
  EXPECT_FALSE(sizes[1].partial);
  EXPECT_TRUE(std::isnan(sizes[1].se_mm));

  writeTextAtomic(dir / "old_sizes.csv",
                  "fruitlet,size_mm,views,frame,detection,x,y,z\n0,8.25,3,2,1,0.1,0.2,0.3\n");
  const auto old_sizes = readSizes(dir / "old_sizes.csv");
  ASSERT_EQ(old_sizes.size(), 1u);
  EXPECT_EQ(old_sizes[0].size_mm, 8.25);
  EXPECT_FALSE(old_sizes[0].partial);
  EXPECT_TRUE(std::isnan(old_sizes[0].se_mm));

  EllipseRow fitted{2, 3, 70.5, 50.25, 40, 38, 12, 230, 9.5, 0.97};
  fitted.partial_mm = 9.25;
  fitted.partial_se_mm = 0.125;
  writeEllipses(dir / "ellipses.csv", {fitted});
  const EllipseRow e = readEllipses(dir / "ellipses.csv").at(0);
  EXPECT_EQ(e.partial_mm, 9.25);
  EXPECT_EQ(e.partial_se_mm, 0.125);
  writeTextAtomic(dir / "old_ellipses.csv",
                  "frame,detection,cx,cy,major_px,minor_px,angle_deg,disparity_px,size_mm,fill\n"
                  "2,3,70.5,50.25,40,38,12,230,9.5,0.97\n");
  const EllipseRow old = readEllipses(dir / "old_ellipses.csv").at(0);
  EXPECT_EQ(old.fill, 0.97);
  EXPECT_TRUE(std::isnan(old.partial_mm));
  EXPECT_TRUE(std::isnan(old.partial_se_mm));
}

}  // namespace
}  // namespace fvp
