// wholeViewGain and its detection credit against hand-computed answers: a
// fruitlet of radius r at depth z fills pi (fx r / z)^2 pixels of a camera
// of focal length fx, and in a map observed free between camera and
// fruitlet its whole silhouette is visible.

#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/pose.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/planning/whole_view_gain.hpp>

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kCentre(0.0, 0.0, 1.0);
const Eigen::Vector3d kEye(0.0, -0.35, 1.0);

StereoCamera camera() { return StereoCamera(1000, 1000, 319.5, 239.5, 640, 480, 0.06); }

/// One scan from kEye of a wall 5 cm behind kCentre: the space in front of
/// it, the fruitlet's place included, is observed free.
DualMap clearMap() {
  AttentionRegion region;
  region.center = kCentre;
  region.radius = 0.06;
  DualMap map(region);
  LabeledCloud cloud;
  cloud.origin = kEye;
  for (double x = -0.04; x <= 0.04; x += 0.0015)
    for (double z = 0.96; z <= 1.04; z += 0.0015) {
      cloud.points.emplace_back(x, 0.05, z);
      cloud.roi.push_back(0);
    }
  map.insert(cloud);
  return map;
}

TEST(DetectionCredit, IsTheShareOfTheDetectionPixelsTheMaskWouldFill) {
  const double fx = 1740, r = 0.005, z = 0.4;
  const double silhouette = kPi * std::pow(fx * r / z, 2);  // 1486.2 px
  EXPECT_NEAR(detectionCredit(0.1, r, z, fx, 200), 0.1 * silhouette / 200, 1e-12);
  EXPECT_DOUBLE_EQ(detectionCredit(0.2, r, z, fx, 200), 1.0);  // 297 px: detected
  EXPECT_DOUBLE_EQ(detectionCredit(0.0, r, z, fx, 200), 0.0);
  // Twice as far, a quarter of the pixels.
  EXPECT_NEAR(detectionCredit(0.1, r, 2 * z, fx, 200), 0.1 * silhouette / 800, 1e-12);
  // Without a pixel count the credit is the visible share itself.
  EXPECT_DOUBLE_EQ(detectionCredit(0.37, r, z, fx, 0), 0.37);
}

TEST(WholeViewGain, SumsTheShareGainedAndTheDetectionsStillNeeded) {
  const DualMap map = clearMap();
  const Pose eye = lookAt(kEye, kCentre);
  WholeViewConfig config;
  config.visibility.surface_samples = 200;
  config.view_gain = 0.5;
  config.min_views = 3;
  // Seen whole and in enough frames: nothing to gain.
  const FruitletTrack done{{kCentre, 0.005}, 1.0, 3, {}};
  EXPECT_DOUBLE_EQ(wholeViewGain(map, camera(), eye, {done}, config), 0.0);
  // Seen at 0.3 in enough frames: the view shows it whole, 1 - 0.3.
  const FruitletTrack partial{{kCentre, 0.005}, 0.3, 3, {}};
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {partial}, config), 0.7, 1e-9);
  // In one frame only: a detection is worth view_gain more. At 0.35 m with
  // fx = 1000 a 5 mm fruitlet fills pi (14.29)^2 = 641 px, so with 1282
  // pixels to a detection this view buys half of one.
  const FruitletTrack once{{kCentre, 0.005}, 0.3, 1, {}};
  config.detect_pixels = 2 * kPi * std::pow(1000 * 0.005 / 0.35, 2);
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {once}, config), 0.7 + 0.5 * 0.5, 1e-9);
  config.detect_pixels = 0;  // credit by the visible share, 1
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {once}, config), 0.7 + 0.5, 1e-9);
  // The terms add over tracks.
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {done, partial, once}, config), 1.9, 1e-9);
}

TEST(MissedViewTrust, FallsByTheShortfallAtTheMissAndFadesWithTheAngle) {
  const double spread = 15 * kPi / 180;
  FruitletTrack t{{kCentre, 0.005}, 0.3, 3, {}};
  EXPECT_DOUBLE_EQ(missedViewTrust(t, kEye, spread), 1.0);  // no miss
  t.missed.push_back({kEye, 0.8});
  EXPECT_NEAR(missedViewTrust(t, kEye, spread), 0.2, 1e-12);  // from the miss itself
  EXPECT_DOUBLE_EQ(missedViewTrust(t, kEye, 0.0), 1.0);       // distrust switched off
  // One spread round the fruitlet (at 0.35 m): 1 - 0.8 e^(-1/2).
  const Eigen::Vector3d beside =
      kCentre + 0.35 * Eigen::Vector3d(std::sin(spread), -std::cos(spread), 0);
  EXPECT_NEAR(missedViewTrust(t, beside, spread), 1 - 0.8 * std::exp(-0.5), 1e-9);
  // Nearer or farther along the same line of sight: the same angle, 0.
  EXPECT_NEAR(missedViewTrust(t, kCentre + 2 * (kEye - kCentre), spread), 0.2, 1e-9);
  // From the far side: 180 deg is 12 spreads, trust is whole.
  EXPECT_NEAR(missedViewTrust(t, kCentre - (kEye - kCentre), spread), 1.0, 1e-12);
  // Two misses multiply.
  t.missed.push_back({beside, 1.0});
  EXPECT_NEAR(missedViewTrust(t, kEye, spread), 0.2 * (1 - std::exp(-0.5)), 1e-9);
}

TEST(WholeViewGain, AViewBesideAMissPromisesLess) {
  const DualMap map = clearMap();
  const Pose eye = lookAt(kEye, kCentre);
  WholeViewConfig config;
  config.visibility.surface_samples = 200;
  config.missed_view_spread = 15 * kPi / 180;
  // The clear map promises the whole fruitlet, 1 - 0.3; a miss from this
  // very pose that saw half of what it promised halves the promise.
  FruitletTrack t{{kCentre, 0.005}, 0.3, 3, {}};
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {t}, config), 0.7, 1e-9);
  t.missed.push_back({kEye, 0.5});
  EXPECT_NEAR(wholeViewGain(map, camera(), eye, {t}, config), 0.5 - 0.3, 1e-9);
}

}  // namespace
}  // namespace fvp
