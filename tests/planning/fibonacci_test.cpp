#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/planning/fibonacci.hpp>

namespace {

constexpr double kPi = 3.14159265358979323846;

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(FibonacciCap, PointsAreUnitAndInsideTheCap) {
  const Eigen::Vector3d axis(0.3, -2.0, 0.5);
  const double half = 50 * kPi / 180;
  const auto points = fvp::fibonacciCap(200, axis, half, 0.7);
  ASSERT_EQ(points.size(), 200u);
  for (const auto& p : points) {
    EXPECT_NEAR(p.norm(), 1.0, 1e-12);
    EXPECT_LE(angleBetween(p, axis), half + 1e-12);
  }
}

TEST(FibonacciCap, EqualAreaSpacing) {
  // The fraction of points within polar angle t of the axis equals the
  // fraction of the cap's area: (1 - cos t) / (1 - cos half).
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const double half = 70 * kPi / 180;
  const int n = 1000;
  const auto points = fvp::fibonacciCap(n, axis, half);
  for (double t : {10.0, 30.0, 45.0, 60.0}) {
    const double theta = t * kPi / 180;
    int inside = 0;
    for (const auto& p : points) inside += angleBetween(p, axis) <= theta;
    const double expected = (1 - std::cos(theta)) / (1 - std::cos(half));
    EXPECT_NEAR(inside / double(n), expected, 1.5 / n) << t;
  }
}

TEST(FibonacciCap, SpiralsOutwardAndSpreadsAround) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  const auto points = fvp::fibonacciCap(60, axis, kPi / 3);
  for (std::size_t i = 1; i < points.size(); ++i)
    EXPECT_GT(angleBetween(points[i], axis), angleBetween(points[i - 1], axis));
  // Evenly spread: the mean direction points along the axis.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= points.size();
  EXPECT_LT(std::hypot(mean.x(), mean.y()), 0.03);
  // No two points closer than a fraction of the mean spacing.
  const double area = 2 * kPi * (1 - std::cos(kPi / 3));
  const double spacing = std::sqrt(area / points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      EXPECT_GT((points[i] - points[j]).norm(), 0.5 * spacing);
}

TEST(FibonacciCap, PhaseRotatesAboutTheAxis) {
  const Eigen::Vector3d axis(0, -1, 0);
  const auto a = fvp::fibonacciCap(20, axis, 1.0, 0.0);
  const auto b = fvp::fibonacciCap(20, axis, 1.0, 0.4);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(angleBetween(a[i], axis), angleBetween(b[i], axis), 1e-12);
    // The angle between the two, seen along the axis, is the phase.
    const Eigen::Vector3d pa = a[i] - a[i].dot(axis) * axis, pb = b[i] - b[i].dot(axis) * axis;
    EXPECT_NEAR(angleBetween(pa, pb), 0.4, 1e-9);
  }
}

TEST(FibonacciCap, BadArgumentsThrow) {
  EXPECT_THROW(fvp::fibonacciCap(5, Eigen::Vector3d::Zero(), 1.0), std::exception);
  EXPECT_THROW(fvp::fibonacciCap(5, Eigen::Vector3d::UnitZ(), 0.0), std::exception);
  EXPECT_TRUE(fvp::fibonacciCap(0, Eigen::Vector3d::UnitZ(), 1.0).empty());
}

TEST(CapDirection, UniformBySolidAngle) {
  fvp::Rng rng(5);
  const Eigen::Vector3d axis(1, 1, 0);
  const double half = kPi / 4;
  const int n = 20000;
  int within = 0;
  const double theta = kPi / 8;
  for (int i = 0; i < n; ++i) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Eigen::Vector3d d = fvp::capDirection(axis, half, u1, u2);
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    EXPECT_LE(angleBetween(d, axis), half + 1e-12);
    within += angleBetween(d, axis) <= theta;
  }
  const double expected = (1 - std::cos(theta)) / (1 - std::cos(half));
  EXPECT_NEAR(within / double(n), expected, 0.015);
}

TEST(FrameAround, IsRightHandedOrthonormal) {
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0.2, 0.1, -3)}) {
    const Eigen::Matrix3d f = fvp::frameAround(axis);
    EXPECT_TRUE((f.transpose() * f).isIdentity(1e-12));
    EXPECT_NEAR(f.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(f.col(2).isApprox(axis.normalized(), 1e-12));
  }
}

}  // namespace
