#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/sizing/hungarian.hpp>
#include <fvp/sizing/metrics.hpp>
#include <numeric>

namespace fvp {
namespace {

SizeRow sized(int fruitlet, double size_mm, double x, double y = 0) {
  SizeRow row;
  row.fruitlet = fruitlet;
  row.size_mm = size_mm;
  row.views = 3;
  row.position = {x, y, 0};
  return row;
}

FruitletTruth truth(int id, double diameter_mm, double x) {
  FruitletTruth t;
  t.id = id;
  t.diameter_mm = diameter_mm;
  t.center = {x, 0, 0};
  return t;
}

// Three matches, one true fruitlet missed, one sized fruitlet spurious.
// By hand: errors 1, 0.5, 0.6 mm on 10, 8, 12 mm -> MAE 0.7, MAPE
// (10 + 6.25 + 5) / 3; R^2 = sxy^2 / (sxx syy) = 10.2^2 / (8 * 13.60667).
TEST(Metrics, HandComputedTable) {
  GroundTruth gt;
  gt.fruitlets = {truth(1, 10, 0), truth(2, 8, 0.05), truth(3, 12, 0.1), truth(4, 9, 0.2)};
  const std::vector<SizeRow> sizes = {sized(0, 11, 0.002), sized(1, 7.5, 0.051),
                                      sized(2, 12.6, 0.1, 0.003), sized(3, 10, 0.3)};
  const Evaluation e = evaluateSizes(sizes, gt);
  ASSERT_EQ(e.matches.size(), 3u);
  EXPECT_EQ(e.matches[0].truth_id, 1);
  EXPECT_EQ(e.matches[1].truth_id, 2);
  EXPECT_EQ(e.matches[2].truth_id, 3);
  EXPECT_NEAR(e.matches[0].distance, 0.002, 1e-12);
  const Metrics m = metricsOf(e);
  EXPECT_EQ(m.gt, 4);
  EXPECT_EQ(m.matched, 3);
  EXPECT_EQ(m.spurious, 1);
  EXPECT_DOUBLE_EQ(m.mp, 75.0);
  EXPECT_NEAR(m.mae_mm, 0.7, 1e-12);
  EXPECT_NEAR(m.mape, (10 + 6.25 + 5) / 3.0, 1e-12);
  EXPECT_NEAR(m.r2, 0.9557814796668301, 1e-12);
  const LineFit fit = fitSizeLine(e.matches);
  EXPECT_NEAR(fit.slope, 1.275, 1e-12);
  EXPECT_NEAR(fit.intercept, -2.383333333333333, 1e-12);
}

TEST(Metrics, PoolingConcatenatesMatchesAndSumsCounts) {
  GroundTruth gt1;
  gt1.fruitlets = {truth(1, 10, 0), truth(2, 8, 0.05), truth(3, 12, 0.1), truth(4, 9, 0.2)};
  const Evaluation a = evaluateSizes(
      {sized(0, 11, 0.002), sized(1, 7.5, 0.051), sized(2, 12.6, 0.1, 0.003), sized(3, 10, 0.3)},
      gt1);
  GroundTruth gt2;
  gt2.fruitlets = {truth(1, 9, 0), truth(2, 13, 0.05)};
  const Evaluation b = evaluateSizes({sized(0, 9.4, 0.001), sized(1, 12.0, 0.049)}, gt2);
  const Metrics m = pooledMetrics({a, b});
  EXPECT_EQ(m.gt, 6);
  EXPECT_EQ(m.matched, 5);
  EXPECT_EQ(m.spurious, 1);
  EXPECT_NEAR(m.mp, 500.0 / 6, 1e-12);  // pooled, not the mean of 75% and 100%
  EXPECT_NEAR(m.mae_mm, 0.7, 1e-12);
  EXPECT_NEAR(m.mape, 6.677350427350428, 1e-12);
  EXPECT_NEAR(m.r2, 0.84777765703108, 1e-12);
}

TEST(Metrics, GateAndMaximumMatching) {
  GroundTruth gt;
  gt.fruitlets = {truth(1, 10, 0), truth(2, 10, 0.012)};
  // Nearest-first would give P -> 1 (4 mm) and leave Q (17 mm from 2)
  // unmatched; the gated assignment matches both: P -> 2 (8 mm), Q -> 1 (5 mm).
  const Evaluation e = evaluateSizes({sized(0, 10, 0.004), sized(1, 10, -0.005)}, gt);
  ASSERT_EQ(e.matches.size(), 2u);
  EXPECT_EQ(e.matches[0].truth_id, 2);
  EXPECT_EQ(e.matches[1].truth_id, 1);
  // Beyond the gate: no match, and a tighter gate drops the 8 mm pair.
  EXPECT_TRUE(evaluateSizes({sized(0, 10, 0.025)}, gt).matches.empty());
  MatchOptions tight;
  tight.gate = 0.006;
  EXPECT_EQ(evaluateSizes({sized(0, 10, 0.004), sized(1, 10, -0.005)}, gt, tight).matches.size(),
            1u);
}

TEST(Metrics, UndefinedMetricsAreNaN) {
  GroundTruth gt;
  gt.fruitlets = {truth(1, 10, 0)};
  const Metrics none = metricsOf(evaluateSizes({}, gt));
  EXPECT_EQ(none.mp, 0);
  EXPECT_TRUE(std::isnan(none.mae_mm));
  EXPECT_TRUE(std::isnan(none.r2));
  const Metrics one = metricsOf(evaluateSizes({sized(0, 11, 0)}, gt));
  EXPECT_DOUBLE_EQ(one.mae_mm, 1.0);
  EXPECT_TRUE(std::isnan(one.r2));  // one point has no line
  EXPECT_TRUE(std::isnan(metricsOf(evaluateSizes({}, GroundTruth{})).mp));
}

// Brute force over every injective assignment of the smaller side.
double bruteForce(const Eigen::MatrixXd& cost) {
  const bool transpose = cost.rows() > cost.cols();
  const Eigen::MatrixXd c = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;
  std::vector<int> columns(c.cols());
  std::iota(columns.begin(), columns.end(), 0);
  double best = INFINITY;
  do {
    double total = 0;
    for (int i = 0; i < c.rows(); ++i) total += c(i, columns[i]);
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  Rng rng(4);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = static_cast<int>(rng.integer(1, 6)),
              cols = static_cast<int>(rng.integer(1, 6));
    Eigen::MatrixXd cost(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) cost(i, j) = std::round(rng.uniform(0, 20));  // ties too
    const std::vector<int> assigned = minimumCostAssignment(cost);
    ASSERT_EQ(static_cast<int>(assigned.size()), rows);
    std::vector<bool> used(cols, false);
    double total = 0;
    int count = 0;
    for (int i = 0; i < rows; ++i) {
      if (assigned[i] < 0) continue;
      ASSERT_FALSE(used[assigned[i]]);
      used[assigned[i]] = true;
      total += cost(i, assigned[i]);
      ++count;
    }
    EXPECT_EQ(count, std::min(rows, cols));
    EXPECT_NEAR(total, bruteForce(cost), 1e-9) << rows << "x" << cols;
  }
}

TEST(Hungarian, EdgeCases) {
  EXPECT_TRUE(minimumCostAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(minimumCostAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd bad(1, 1);
  bad(0, 0) = NAN;
  EXPECT_THROW(minimumCostAssignment(bad), Error);
}

}  // namespace
}  // namespace fvp

namespace fvp {
namespace {

// Sizes 10 (whole, se 0.4: error 1 outside 2 SE), 8.4 (partial, se 0.3:
// error 0.4 within), 12 (whole, no se), and a spurious partial one; four
// true fruitlets.
TEST(Metrics, WithoutPartialSizesAndWithinTwoStandardErrors) {
  GroundTruth gt;
  gt.fruitlets = {truth(1, 9, 0), truth(2, 8, 0.05), truth(3, 12, 0.1), truth(4, 9, 0.2)};
  std::vector<SizeRow> sizes = {sized(0, 10, 0), sized(1, 8.4, 0.05), sized(2, 12, 0.1),
                                sized(3, 9, 0.4)};
  sizes[0].se_mm = 0.4;
  sizes[1].partial = sizes[3].partial = true;
  sizes[1].se_mm = 0.3;
  const Evaluation e = evaluateSizes(sizes, gt);
  EXPECT_EQ(e.sized_partial, 2);
  const Metrics all = metricsOf(e);
  EXPECT_DOUBLE_EQ(all.mp, 75);
  EXPECT_EQ(all.spurious, 1);
  const Metrics whole = metricsOf(wholeViewsOnly(e));
  EXPECT_DOUBLE_EQ(whole.mp, 50);
  EXPECT_EQ(whole.spurious, 0);
  EXPECT_DOUBLE_EQ(whole.mape, (100.0 / 9 + 0) / 2);
  const Coverage coverage = coverageOf(e, 2);
  EXPECT_EQ(coverage.with_se, 2);
  EXPECT_EQ(coverage.within, 1);
  EXPECT_DOUBLE_EQ(coverage.share(), 0.5);
  EXPECT_EQ(poolEvaluations({e, e}).sized_partial, 4);
  EXPECT_TRUE(std::isnan(coverageOf(Evaluation{}).share()));
}

}  // namespace
}  // namespace fvp
