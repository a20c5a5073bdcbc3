#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fvp/map/frontiers.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <set>
#include <tuple>

namespace {

constexpr double kPi = 3.14159265358979323846;

fvp::AttentionRegion region() {
  fvp::AttentionRegion r;
  r.center = Eigen::Vector3d(0.0, 0.0, 1.0);
  r.radius = 0.06;
  return r;
}

/// A map that saw one 12 mm "fruitlet" (ROI) in front of a leaf (non-ROI)
/// from 0.4 m on the -y side: ROI voxels with free space in front and
/// unknown space around them, so ROI frontiers exist.
fvp::DualMap observedMap() {
  fvp::DualMap map(region());
  fvp::LabeledCloud cloud;
  cloud.origin = region().center + Eigen::Vector3d(0, -0.4, 0);
  for (double a = -kPi / 2; a <= kPi / 2; a += 0.05)
    for (double b = -kPi / 2; b <= kPi / 2; b += 0.05) {
      const Eigen::Vector3d d(std::sin(a) * std::cos(b), -std::cos(a) * std::cos(b), std::sin(b));
      cloud.points.push_back(region().center + 0.006 * d);
      cloud.roi.push_back(1);
    }
  for (double x = -0.05; x <= 0.05; x += 0.004)
    for (double z = -0.05; z <= 0.05; z += 0.004) {
      cloud.points.push_back(region().center + Eigen::Vector3d(x, 0.03, z));
      cloud.roi.push_back(0);
    }
  map.insert(cloud);
  return map;
}

fvp::StereoCamera smallCamera() {
  return fvp::StereoCamera(290, 290, 179.5, 134.5, 360, 270, 0.06);
}

fvp::PlannerConfig fvpConfig() {
  fvp::PlannerConfig c;
  c.gain.rays_x = 8;
  c.gain.rays_y = 6;
  c.sampling.points_per_target = 5;
  c.sampling.max_targets = 6;
  return c;
}

TEST(ViewpointPlanner, FvpCandidatesTargetRoiFrontiersAndCarryTheirUtility) {
  const fvp::DualMap map = observedMap();
  const auto frontiers = fvp::roiFrontierTargets(map);
  ASSERT_FALSE(frontiers.empty());
  std::set<std::tuple<double, double, double>> frontier_set;
  for (const auto& f : frontiers) frontier_set.emplace(f.x(), f.y(), f.z());

  const Eigen::Vector3d side(0, -1, 0);
  fvp::ViewpointPlanner planner(fvpConfig(), region(), side, 7);
  const fvp::Pose current = fvp::lookAt(region().center + 0.4 * side, region().center);
  const fvp::ProposalRound round = planner.propose(map, smallCamera(), current, nullptr);
  EXPECT_EQ(round.targets, frontiers.size());
  EXPECT_FALSE(round.fallback);
  ASSERT_EQ(round.candidates.size(), std::min<std::size_t>(6, frontiers.size()) * 5);
  bool some_gain = false;
  for (const fvp::Candidate& c : round.candidates) {
    EXPECT_EQ(frontier_set.count({c.target.x(), c.target.y(), c.target.z()}), 1u);
    EXPECT_NEAR(c.sensor_distance, 0.40, 1e-12);
    EXPECT_NEAR(c.pose.linear().col(2).dot((c.target - c.position()).normalized()), 1.0, 1e-12);
    EXPECT_GE(c.ig, 0.0);
    EXPECT_LE(c.ig, 1.0);
    EXPECT_DOUBLE_EQ(c.ig, c.gain.attention);
    EXPECT_NEAR(c.cost, (c.position() - current.translation()).norm(), 1e-12);
    EXPECT_NEAR(c.utility, c.ig - 0.2 * c.cost, 1e-12);
    some_gain = some_gain || c.ig > 0;
  }
  EXPECT_TRUE(some_gain);
}

TEST(ViewpointPlanner, WithoutFrontiersItSamplesAroundTheAttentionRegion) {
  const fvp::DualMap empty(region());
  fvp::ViewpointPlanner planner(fvpConfig(), region(), Eigen::Vector3d(0, -1, 0), 1);
  const fvp::Pose current = fvp::lookAt(Eigen::Vector3d(0, -0.4, 1.0), region().center);
  const fvp::ProposalRound round = planner.propose(empty, smallCamera(), current, nullptr);
  EXPECT_TRUE(round.fallback);
  EXPECT_EQ(round.targets, 0u);
  ASSERT_EQ(round.candidates.size(), 48u);
  for (const auto& c : round.candidates) {
    EXPECT_TRUE(c.target == region().center);
    // Nothing observed: every voxel in attention is unknown, so a view whose
    // rays reach the region has attention IG 1 on those rays.
    EXPECT_GT(c.ig, 0.0);
  }
  // Forced fallback on a map with frontiers does the same.
  const fvp::DualMap map = observedMap();
  const fvp::ProposalRound forced = planner.propose(map, smallCamera(), current, nullptr, 1, true);
  EXPECT_TRUE(forced.fallback);
  for (const auto& c : forced.candidates) EXPECT_TRUE(c.target == region().center);
}

TEST(ViewpointPlanner, NonAttentionVariantUsesUnknownGain) {
  const fvp::DualMap map = observedMap();
  fvp::PlannerConfig config = fvpConfig();
  config.gain_kind = fvp::GainKind::Unknown;
  fvp::ViewpointPlanner planner(config, region(), Eigen::Vector3d(0, -1, 0), 7);
  const fvp::Pose current = fvp::lookAt(Eigen::Vector3d(0, -0.4, 1.0), region().center);
  const fvp::ProposalRound round = planner.propose(map, smallCamera(), current, nullptr);
  ASSERT_FALSE(round.candidates.empty());
  for (const auto& c : round.candidates) EXPECT_DOUBLE_EQ(c.ig, c.gain.unknown);
}

fvp::PlannerConfig wholeViewConfig() {
  fvp::PlannerConfig c = fvpConfig();
  c.gain_kind = fvp::GainKind::WholeView;
  return c;
}

/// The robot side of these tests and the camera 0.4 m out on it.
const Eigen::Vector3d kSide(0, -1, 0);
fvp::Pose sidePose() { return fvp::lookAt(region().center + 0.4 * kSide, region().center); }

/// One whole-view proposal round on observedMap() from sidePose().
fvp::ProposalRound wholeViewRound(const fvp::PlannerConfig& config,
                                  const fvp::WholeViewInputs& whole) {
  return fvp::ViewpointPlanner(config, region(), kSide, 7)
      .propose(observedMap(), smallCamera(), sidePose(), nullptr, 1, false, whole);
}

TEST(ViewpointPlanner, WholeViewAddsViewsAroundUnfinishedFruitletsAndScoresGainPerSecond) {
  const fvp::PlannerConfig config = wholeViewConfig();
  const fvp::Pose current = sidePose();
  // One fruitlet seen whole, one only a third: views are sampled around the
  // second alone, and every view costs its distance (as seconds) plus 1.
  fvp::WholeViewInputs whole;
  const Eigen::Vector3d hidden = region().center + Eigen::Vector3d(0.02, 0, 0.01);
  whole.tracks = {{{region().center, 0.006}, 1.0, 3, {}}, {{hidden, 0.005}, 0.3, 3, {}}};
  whole.seconds = [&](const fvp::Pose& p) {
    return 1.0 + (p.translation() - current.translation()).norm();
  };
  fvp::ViewpointPlanner plain(fvpConfig(), region(), kSide, 7);
  const std::size_t roi_views =
      plain.propose(observedMap(), smallCamera(), current, nullptr).candidates.size();
  const fvp::ProposalRound round = wholeViewRound(config, whole);
  ASSERT_EQ(round.candidates.size(), roi_views + 5);
  int around_hidden = 0;
  for (const fvp::Candidate& c : round.candidates) {
    around_hidden += c.target == hidden;
    EXPECT_GE(c.whole_gain, 0.0);
    EXPECT_LE(c.whole_gain, 0.7 + 1e-12);  // only the second fruitlet can gain, at most 1 - 0.3
    EXPECT_DOUBLE_EQ(c.seconds, whole.seconds(c.pose));
    EXPECT_NEAR(c.utility, (c.whole_gain + config.whole_view.lambda * c.ig) / c.seconds, 1e-12);
  }
  EXPECT_EQ(around_hidden, 5);
}

TEST(ViewpointPlanner, WholeViewRegionPointsAddACapAroundTheAttentionRegion) {
  fvp::PlannerConfig config = wholeViewConfig();
  fvp::WholeViewInputs whole;
  whole.tracks = {{{region().center, 0.006}, 1.0, 3, {}}};  // finished: no views of its own
  const std::size_t without = wholeViewRound(config, whole).candidates.size();
  config.whole_view.region_points = 7;
  const fvp::ProposalRound round = wholeViewRound(config, whole);
  ASSERT_EQ(round.candidates.size(), without + 7);
  int on_cap = 0;
  for (const fvp::Candidate& c : round.candidates) {
    if (c.target != region().center) continue;
    ++on_cap;
    // At the sensor distance, within the cap's half angle of the robot side.
    EXPECT_NEAR((c.position() - region().center).norm(), config.sampling.sensor_distance, 1e-9);
    EXPECT_LE(std::acos((c.position() - region().center).normalized().dot(kSide)),
              config.sampling.cap_half_angle + 1e-9);
  }
  EXPECT_EQ(on_cap, 7);
}

/// EDS with the paper's six views, facing -y.
fvp::ViewpointPlanner sixViewEds() {
  fvp::PlannerConfig config;
  config.sampler = fvp::SamplerKind::EvenSphere;
  config.gain_kind = fvp::GainKind::None;
  config.sampling.sphere_points = 6;
  return fvp::ViewpointPlanner(config, region(), Eigen::Vector3d(0, -1, 0), 0);
}

TEST(ViewpointPlanner, EvenSphereVisitsInOrderThenIsExhausted) {
  const fvp::DualMap map(region());
  fvp::ViewpointPlanner planner = sixViewEds();
  EXPECT_TRUE(std::isinf(planner.threshold()));
  const fvp::Pose current = fvp::Pose::Identity();
  fvp::ProposalRound r = planner.propose(map, smallCamera(), current, nullptr);
  ASSERT_EQ(r.candidates.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.candidates[i].index, i);
    EXPECT_EQ(r.candidates[i].utility, 0.0);
    EXPECT_TRUE(std::isnan(r.candidates[i].ig));
  }
  planner.roundFinished(r.candidates[2]);  // 0 and 1 were unreachable, 2 was visited
  r = planner.propose(map, smallCamera(), current, nullptr);
  ASSERT_EQ(r.candidates.size(), 3u);
  EXPECT_EQ(r.candidates.front().index, 3);
  EXPECT_FALSE(r.exhausted);
  planner.roundFinished(std::nullopt);  // none of the rest reachable
  r = planner.propose(map, smallCamera(), current, nullptr);
  EXPECT_TRUE(r.exhausted);
  EXPECT_TRUE(r.candidates.empty());
}

TEST(ViewpointPlanner, EvenSphereIsVisitedInTheShortestOrderFromTheFirstPose) {
  const fvp::DualMap map(region());
  fvp::ViewpointPlanner planner = sixViewEds();
  const fvp::Pose current =
      fvp::lookAt(region().center + Eigen::Vector3d(0.2, -0.3, 0.1), region().center);
  const fvp::ProposalRound r = planner.propose(map, smallCamera(), current, nullptr);
  ASSERT_EQ(r.candidates.size(), 6u);
  std::vector<Eigen::Vector3d> eyes;
  for (const auto& c : r.candidates) eyes.push_back(c.position());
  const auto length = [&](const std::vector<int>& order) {
    double sum = 0;
    Eigen::Vector3d at = current.translation();
    for (int i : order) {
      sum += (eyes[static_cast<std::size_t>(i)] - at).norm();
      at = eyes[static_cast<std::size_t>(i)];
    }
    return sum;
  };
  std::vector<int> order = {0, 1, 2, 3, 4, 5};
  const double visited = length(order);  // candidates come in visiting order
  double shortest = visited;
  while (std::next_permutation(order.begin(), order.end()))
    shortest = std::min(shortest, length(order));
  EXPECT_NEAR(visited, shortest, 1e-12);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r.candidates[static_cast<std::size_t>(i)].index, i);
}

TEST(ViewpointPlanner, SameSeedSameProposals) {
  const fvp::DualMap map = observedMap();
  const fvp::Pose current = fvp::lookAt(Eigen::Vector3d(0, -0.4, 1.0), region().center);
  fvp::PlannerConfig config = fvpConfig();
  config.sampler = fvp::SamplerKind::RoiRandom;
  config.gain_kind = fvp::GainKind::Unknown;
  config.sampling.random_candidates = 20;
  fvp::ViewpointPlanner a(config, region(), Eigen::Vector3d(0, -1, 0), 11);
  fvp::ViewpointPlanner b(config, region(), Eigen::Vector3d(0, -1, 0), 11);
  for (int round = 0; round < 2; ++round) {
    const auto ra = a.propose(map, smallCamera(), current, nullptr, 2);
    const auto rb = b.propose(map, smallCamera(), current, nullptr, 1);
    ASSERT_EQ(ra.candidates.size(), rb.candidates.size());
    for (std::size_t i = 0; i < ra.candidates.size(); ++i) {
      EXPECT_TRUE(ra.candidates[i].pose.isApprox(rb.candidates[i].pose, 0));
      EXPECT_EQ(ra.candidates[i].utility, rb.candidates[i].utility);
    }
  }
}

}  // namespace
