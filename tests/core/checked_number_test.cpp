// The validation layer: whole-text parsing of finite numbers and integers
// without overflow, and range descriptions.
#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>
#include <limits>

namespace fvp {
namespace {

TEST(ParseFinite, AcceptsOnlyWholeFiniteNumbers) {
  EXPECT_EQ(parseFinite("0.25"), 0.25);
  EXPECT_EQ(parseFinite("-1e3"), -1000.0);
  for (const char* bad : {"", " 1", "1 ", "1x", "nan", "NaN", "inf", "-inf", "1e999", "0x", "--1"})
    EXPECT_FALSE(parseFinite(bad)) << "'" << bad << "'";
}

TEST(ParseInteger, RefusesOverflowAndOutOfRange) {
  EXPECT_EQ(parseInteger("42", 0, 100), 42);
  EXPECT_EQ(parseInteger("-1", -1, 1), -1);
  EXPECT_FALSE(parseInteger("101", 0, 100));
  EXPECT_FALSE(parseInteger("99999999999999999999", 0, std::numeric_limits<long long>::max()));
  EXPECT_FALSE(parseInteger("1.5", 0, 10));
  EXPECT_FALSE(parseInteger("1e3", 0, 10000));
}

TEST(FitsInt, IsFalseForFractionsNonFiniteAndOverflow) {
  EXPECT_TRUE(fitsInt(-3));
  EXPECT_FALSE(fitsInt(0.5));
  EXPECT_FALSE(fitsInt(std::nan("")));
  EXPECT_FALSE(fitsInt(3e9));
  EXPECT_FALSE(fitsInt(std::numeric_limits<double>::infinity()));
}

TEST(Range, ChecksEndsAndDescribesItself) {
  EXPECT_TRUE(Range::unitPositive().contains(1.0));
  EXPECT_FALSE(Range::unitPositive().contains(0.0));
  EXPECT_EQ(Range::unitPositive().describe(), "in (0, 1]");
  EXPECT_EQ(Range::nonNegative(std::numeric_limits<double>::max()).describe(), ">= 0");
  EXPECT_EQ(Range::finite().describe(), "finite");
  EXPECT_EQ(rangeProblem(2, Range::closed(0, 1)), "must be in [0, 1], not 2");
  EXPECT_EQ(rangeProblem(std::nan(""), Range::finite()), "must be finite, not nan");
  EXPECT_TRUE(rangeProblem(0.5, Range::closed(0, 1)).empty());
}

// Components near 1e200 overflow a plain norm (to inf, normalising to zero);
// (1, 1, 0, 0)/sqrt(2) is a quarter turn about x whatever the scale.
TEST(MakePose, NormalisesHugeQuaternionsWithoutOverflow) {
  const Pose pose =
      makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1e200, 1e200, 0, 0), "test");
  const Eigen::Vector3d y_turned = pose.linear() * Eigen::Vector3d::UnitY();
  EXPECT_NEAR((y_turned - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_THROW(makePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0), "test"), Error);
}

}  // namespace
}  // namespace fvp
