#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/rng.hpp>

namespace fvp {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, UniformHasTheMomentsOfUniform) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(2.0, 4.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 4.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 3.0, 0.01);
  EXPECT_NEAR(var, 4.0 / 12.0, 0.005);
}

TEST(Rng, IntegerCoversBothEndsEvenly) {
  Rng rng(7);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) ++counts[rng.integer(-1, 1) + 1];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(Rng, NormalHasTheRequestedMeanAndDeviation) {
  Rng rng(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(1.5, 0.5);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.5, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.5, 0.01);
}

TEST(Rng, UnitVectorsAreUnitAndCentred) {
  Rng rng(5);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 50000; ++i) {
    const Eigen::Vector3d v = rng.unitVector();
    ASSERT_NEAR(v.norm(), 1, 1e-12);
    sum += v;
  }
  EXPECT_LT((sum / 50000).norm(), 0.02);
}

TEST(Rng, ForksAreReproducibleAndIndependentOfUse) {
  Rng a(9), b(9);
  for (int i = 0; i < 10; ++i) a.next();  // using the parent does not change its forks
  Rng fa = a.fork(3), fb = b.fork(3), other = b.fork(4);
  const auto x = fa.next();
  EXPECT_EQ(x, fb.next());
  EXPECT_NE(x, other.next());
}

}  // namespace
}  // namespace fvp
