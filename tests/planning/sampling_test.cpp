#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fvp/planning/sampling.hpp>
#include <fvp/robot/workspace_tree.hpp>

namespace {

constexpr double kPi = 3.14159265358979323846;

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The candidate's optical axis (+z) points at its target, and it lies on
/// the cap around `axis`.
void expectLooksAtTarget(const fvp::Candidate& c, const Eigen::Vector3d& axis, double half) {
  const Eigen::Vector3d to_target = c.target - c.position();
  EXPECT_NEAR(angleBetween(c.pose.linear().col(2), to_target), 0.0, 1e-9);
  EXPECT_TRUE((c.pose.linear().transpose() * c.pose.linear()).isIdentity(1e-9));
  EXPECT_NEAR(c.pose.linear().determinant(), 1.0, 1e-9);
  EXPECT_NEAR(c.sensor_distance, to_target.norm(), 1e-12);
  EXPECT_LE(angleBetween(c.position() - c.target, axis), half + 1e-9);
  // Image "up" (-y) as close to world up as the view allows: x is horizontal.
  EXPECT_NEAR(c.pose.linear().col(0).z(), 0.0, 1e-9);
  EXPECT_LT(c.pose.linear().col(1).z(), 0.0);
}

std::vector<Eigen::Vector3d> someTargets() {
  return {{0.01, 0.0, 1.2}, {-0.02, 0.01, 1.23}, {0.0, -0.03, 1.18}, {0.03, 0.02, 1.21}};
}

TEST(Sampling, FibonacciCandidatesLookAtTheirTargetFromTheSensorDistance) {
  fvp::SamplingConfig config;
  config.sensor_distance = 0.37;
  config.points_per_target = 9;
  config.max_targets = 10;
  const Eigen::Vector3d axis(0, -1, 0);
  fvp::Rng rng(1);
  const auto targets = someTargets();
  const auto candidates = fvp::sampleFibonacciAroundTargets(targets, config, axis, rng);
  ASSERT_EQ(candidates.size(), targets.size() * 9);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const fvp::Candidate& c = candidates[i];
    EXPECT_EQ(c.index, static_cast<int>(i));
    EXPECT_NEAR(c.sensor_distance, 0.37, 1e-12);
    EXPECT_TRUE(c.target.isApprox(targets[i / 9], 1e-15));
    expectLooksAtTarget(c, axis, config.cap_half_angle);
  }
}

TEST(Sampling, AtMostMaxTargetsDistinctTargets) {
  fvp::SamplingConfig config;
  config.max_targets = 3;
  config.points_per_target = 2;
  std::vector<Eigen::Vector3d> targets;
  for (int i = 0; i < 50; ++i) targets.emplace_back(0.001 * i, 0, 1);
  fvp::Rng rng(9);
  const auto candidates =
      fvp::sampleFibonacciAroundTargets(targets, config, Eigen::Vector3d(0, -1, 0), rng);
  ASSERT_EQ(candidates.size(), 6u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(candidates[2 * k].target == candidates[2 * k + 1].target);
    if (k > 0) {
      EXPECT_GT(candidates[2 * k].target.x(), candidates[2 * k - 1].target.x());
    }
  }
}

TEST(Sampling, FallbackLooksAtTheAttentionRegionCentre) {
  fvp::AttentionRegion region;
  region.center = Eigen::Vector3d(0.1, -0.2, 1.4);
  fvp::SamplingConfig config;
  config.fallback_points = 30;
  fvp::Rng rng(2);
  const Eigen::Vector3d axis(0.2, -1, 0.1);
  const auto candidates = fvp::sampleAroundRegion(region, config, axis, rng);
  ASSERT_EQ(candidates.size(), 30u);
  for (const auto& c : candidates) {
    EXPECT_TRUE(c.target == region.center);
    EXPECT_NEAR(c.sensor_distance, config.sensor_distance, 1e-12);
    expectLooksAtTarget(c, axis, config.cap_half_angle);
  }
}

TEST(Sampling, RandomAroundTargetsStaysInTheDistanceRange) {
  fvp::SamplingConfig config;
  config.random_candidates = 500;
  const Eigen::Vector3d axis(0, -1, 0);
  fvp::Rng rng(4);
  const auto targets = someTargets();
  const auto candidates = fvp::sampleRandomAroundTargets(targets, config, axis, rng);
  ASSERT_EQ(candidates.size(), 500u);
  double lo = 1, hi = 0;
  std::vector<int> per_target(targets.size(), 0);
  for (const auto& c : candidates) {
    EXPECT_GE(c.sensor_distance, 0.3 - 1e-12);
    EXPECT_LE(c.sensor_distance, 0.5 + 1e-12);
    lo = std::min(lo, c.sensor_distance);
    hi = std::max(hi, c.sensor_distance);
    expectLooksAtTarget(c, axis, config.cap_half_angle);
    for (std::size_t t = 0; t < targets.size(); ++t) per_target[t] += c.target == targets[t];
  }
  EXPECT_LT(lo, 0.31);
  EXPECT_GT(hi, 0.49);
  for (int n : per_target) EXPECT_GT(n, 80);  // each of 4 targets ~125 times
  EXPECT_TRUE(fvp::sampleRandomAroundTargets({}, config, axis, rng).empty());
}

TEST(Sampling, SphereSamplersLookAtTheRegionCentre) {
  fvp::AttentionRegion region;
  region.center = Eigen::Vector3d(0, 0, 1.3);
  fvp::SamplingConfig config;
  config.sphere_distance = 0.45;
  config.sphere_points = 7;
  config.random_candidates = 40;
  const Eigen::Vector3d axis(0, -1, 0);
  fvp::Rng rng(3);
  const auto random = fvp::sampleRandomOnSphere(region, config, axis, rng);
  const auto even = fvp::evenSphereViewpoints(region, config, axis);
  ASSERT_EQ(random.size(), 40u);
  ASSERT_EQ(even.size(), 7u);
  for (const auto* set : {&random, &even})
    for (const auto& c : *set) {
      EXPECT_NEAR(c.sensor_distance, 0.45, 1e-12);
      EXPECT_TRUE(c.target == region.center);
      expectLooksAtTarget(c, axis, config.cap_half_angle);
    }
  // EDS starts at the pole: the view straight from the robot side.
  EXPECT_LT(angleBetween(even.front().position() - region.center, axis), 0.35);
}

TEST(Sampling, CandidatesOutsideTheWorkspaceAreDiscarded) {
  // A workspace of one box in the robot base frame; the base is turned and
  // shifted so that the world query goes through the base pose.
  const double res = 0.05;
  fvp::WorkspaceTree workspace(res);
  const Eigen::Vector3d lo(-0.3, -0.6, 0.2), hi(0.3, -0.2, 0.8);
  for (double x = lo.x(); x <= hi.x() + 1e-9; x += res / 2)
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += res / 2)
      for (double z = lo.z(); z <= hi.z() + 1e-9; z += res / 2) workspace.insert({x, y, z});
  fvp::Pose base = fvp::Pose::Identity();
  base.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base.translation() = Eigen::Vector3d(0.2, -0.1, 0.7);
  workspace.setBasePose(base);

  fvp::SamplingConfig config;
  config.points_per_target = 40;
  fvp::Rng rng(6);
  const Eigen::Vector3d target = base * Eigen::Vector3d(0, 0.05, 0.5);
  std::vector<fvp::Candidate> candidates = fvp::sampleFibonacciAroundTargets(
      {target}, config, base.linear() * -Eigen::Vector3d::UnitY(), rng);
  const std::vector<fvp::Candidate> all = candidates;
  const std::size_t removed = fvp::keepInWorkspace(candidates, workspace);
  EXPECT_EQ(removed + candidates.size(), all.size());
  auto inBox = [&](const Eigen::Vector3d& world, double margin) {
    const Eigen::Vector3d p = base.inverse() * world;
    return (p.array() >= lo.array() - margin).all() && (p.array() <= hi.array() + margin).all();
  };
  std::size_t kept = 0, clearly_inside = 0;
  for (const auto& c : all) {
    const bool is_kept = std::any_of(candidates.begin(), candidates.end(),
                                     [&](const auto& k) { return k.index == c.index; });
    kept += is_kept;
    if (inBox(c.position(), -res)) {
      ++clearly_inside;
      EXPECT_TRUE(is_kept) << c.position().transpose();
    }
    if (!inBox(c.position(), res)) {
      EXPECT_FALSE(is_kept) << c.position().transpose();
    }
  }
  EXPECT_GT(clearly_inside, 0u);
  EXPECT_LT(kept, all.size());  // some fall outside the box
  for (const auto& c : candidates) EXPECT_TRUE(workspace.contains(c.position()));
}

}  // namespace
