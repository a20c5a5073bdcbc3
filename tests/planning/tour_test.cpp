// shortTour against brute force over every visiting order, and on a circle
// whose shortest open path is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/planning/tour.hpp>
#include <limits>
#include <numeric>

namespace {

using Points = std::vector<Eigen::Vector3d>;

Points randomPoints(fvp::Rng& rng, int n) {
  Points points;
  for (int i = 0; i < n; ++i)
    points.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return points;
}

// The shortest open path, written independently: recursive search over
// every unvisited point.
double bruteForce(const Eigen::Vector3d& at, const Points& points, std::vector<bool>& used) {
  double best = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (used[i]) continue;
    any = true;
    used[i] = true;
    best = std::min(best, (points[i] - at).norm() + bruteForce(points[i], points, used));
    used[i] = false;
  }
  return any ? best : 0.0;
}

bool isPermutation(std::vector<std::size_t> order, std::size_t n) {
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), 0);
  return order == all;
}

TEST(ShortTour, MatchesBruteForceUpToEightPoints) {
  fvp::Rng rng(5);
  for (int n = 1; n <= 8; ++n)
    for (int trial = 0; trial < 5; ++trial) {
      const Points points = randomPoints(rng, n);
      const Eigen::Vector3d start(rng.uniform(-1, 1), rng.uniform(-1, 1), 2.0);
      const auto order = fvp::shortTour(start, points);
      ASSERT_TRUE(isPermutation(order, points.size()));
      std::vector<bool> used(points.size(), false);
      EXPECT_NEAR(fvp::tourLength(start, points, order), bruteForce(start, points, used), 1e-9);
    }
}

TEST(ShortTour, WalksAroundACircle) {
  // Twelve points on a unit circle in scrambled order, starting beside one of
  // them: the shortest open path walks around the circle, 11 chords.
  const int n = 12;
  Points points;
  for (int k : {5, 0, 9, 3, 11, 7, 1, 8, 2, 10, 4, 6}) {
    const double a = 2 * M_PI * k / n;
    points.emplace_back(std::cos(a), std::sin(a), 0);
  }
  const Eigen::Vector3d start(1.1, 0, 0);  // beside angle 0
  const auto order = fvp::shortTour(start, points);
  ASSERT_TRUE(isPermutation(order, points.size()));
  const double chord = 2 * std::sin(M_PI / n);
  EXPECT_NEAR(fvp::tourLength(start, points, order), 0.1 + 11 * chord, 1e-9);
}

TEST(ShortTour, TwoOptIsNoLongerThanNearestNeighbour) {
  fvp::Rng rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Points points = randomPoints(rng, 15);
    const Eigen::Vector3d start = Eigen::Vector3d::Zero();
    const auto order = fvp::shortTour(start, points);
    ASSERT_TRUE(isPermutation(order, points.size()));
    EXPECT_LE(
        fvp::tourLength(start, points, order),
        fvp::tourLength(start, points, fvp::detail::nearestNeighbourTour(start, points)) + 1e-12);
  }
}

}  // namespace
