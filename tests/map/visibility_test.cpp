// visibleFraction against geometry with a known answer: a plate whose edge
// is a voxel boundary and passes through the line of sight hides exactly half
// of a fruitlet's silhouette; with nothing in front it is all visible; an
// unobserved map hides it behind unknown voxels; a camera looking away sees
// none of it.

#include <gtest/gtest.h>

#include <fvp/core/pose.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/visibility.hpp>

namespace fvp {
namespace {

const Eigen::Vector3d kFruitlet(0.0, 0.0, 1.0);
const Eigen::Vector3d kEye(0.0, -0.35, 1.0);

AttentionRegion region() {
  AttentionRegion r;
  r.center = kFruitlet;
  r.radius = 0.06;
  return r;
}

StereoCamera camera() { return StereoCamera(1000, 1000, 319.5, 239.5, 640, 480, 0.06); }

/// One scan from kEye: a wall behind the fruitlet (rays through its place
/// clear free space) and, when `plate`, a plate 3 cm in front of it covering
/// x >= 0. The plate's points sit at fine-voxel centres of x in [0, 3 cm], so
/// its edge is the voxel boundary x = 0, on the line of sight.
DualMap scene(bool plate, bool fruitlet_surface = false) {
  DualMap map(region());
  LabeledCloud cloud;
  cloud.origin = kEye;
  auto add = [&](const Eigen::Vector3d& p, bool roi) {
    cloud.points.push_back(p);
    cloud.roi.push_back(roi ? 1 : 0);
  };
  for (double x = -0.04; x <= 0.04; x += 0.0015)
    for (double z = 0.96; z <= 1.04; z += 0.0015) add({x, 0.05, z}, false);
  const double res = map.config().fine_resolution;
  if (plate)
    for (int i = 0; i < 10; ++i)
      for (double z = 0.97; z <= 1.03; z += 0.0015) add({(i + 0.5) * res, -0.03, z}, false);
  if (fruitlet_surface)
    for (double a = -1.5; a <= 1.5; a += 0.1)
      for (double b = -1.5; b <= 1.5; b += 0.1)
        add(kFruitlet + 0.005 * Eigen::Vector3d(std::sin(a) * std::cos(b),
                                                -std::cos(a) * std::cos(b), std::sin(b)),
            true);
  map.insert(cloud);
  return map;
}

VisibilityOptions fine() {
  VisibilityOptions o;
  o.surface_samples = 400;
  return o;
}

const FruitletSphere kSphere{kFruitlet, 0.005};

TEST(Visibility, PlateThroughTheLineOfSightHidesHalf) {
  const DualMap map = scene(true);
  EXPECT_NEAR(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, fine()), 0.5, 0.03);
}

TEST(Visibility, NothingInFrontMeansAllVisible) {
  const DualMap map = scene(false);
  EXPECT_NEAR(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, fine()), 1.0, 1e-9);
}

TEST(Visibility, TheFruitletsOwnVoxelsDoNotHideIt) {
  const DualMap map = scene(false, true);
  EXPECT_NEAR(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, fine()), 1.0, 1e-9);
}

TEST(Visibility, UnknownSpaceHidesByItsFreePath) {
  const DualMap map(region());  // nothing observed
  VisibilityOptions o = fine();
  o.unknown_free_path = 1e-4;  // opaque
  EXPECT_LT(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, o), 1e-6);
  o.unknown_free_path = 1e9;  // clear
  EXPECT_NEAR(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, o), 1.0, 1e-6);
}

TEST(Visibility, OutOfViewOrRangeIsHidden) {
  const DualMap map = scene(false);
  const Pose away = lookAt(kEye, kEye + Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(visibleFraction(map, camera(), away, kSphere, fine()), 0.0);
  VisibilityOptions short_range = fine();
  short_range.max_range = 0.2;
  EXPECT_EQ(visibleFraction(map, camera(), lookAt(kEye, kFruitlet), kSphere, short_range), 0.0);
}

TEST(Visibility, RayVisibilityMultipliesUnknownVoxels) {
  const DualMap map(region());
  // 9 fine voxels of 3 mm along x from a voxel boundary, none observed:
  // exp(-0.003 / 0.03) each.
  const double v = rayVisibility(map, Eigen::Vector3d(0.0001, 0.0015, 1.0015),
                                 Eigen::Vector3d::UnitX(), 0.027 - 0.0002, 0.03);
  EXPECT_NEAR(v, std::exp(-9 * 0.1), 1e-12);
  // Outside the Attention Region the coarse 1 cm voxels answer: 3 of them.
  const double coarse = rayVisibility(map, Eigen::Vector3d(0.5001, 0.5005, 1.0005),
                                      Eigen::Vector3d::UnitX(), 0.0298, 0.03);
  EXPECT_NEAR(coarse, std::exp(-3 * 0.01 / 0.03), 1e-12);
}

TEST(Visibility, UnknownSpaceOccludesOnlyWithinItsDepthOfTheEnd) {
  const DualMap map(region());
  // The same 9 fine voxels; with a depth of 2 cm only the voxels the last
  // 2 cm of the segment cross count: it ends 0.1 mm short of x = 2.7 cm, so
  // they are those from x = 0.6 cm on, 7 of them.
  const Eigen::Vector3d origin(0.0001, 0.0015, 1.0015);
  const double length = 0.027 - 0.0002;
  EXPECT_NEAR(rayVisibility(map, origin, Eigen::Vector3d::UnitX(), length, 0.03, 0.02),
              std::exp(-7 * 0.1), 1e-12);
  // A depth past the segment's length counts them all, as no depth does.
  EXPECT_NEAR(rayVisibility(map, origin, Eigen::Vector3d::UnitX(), length, 0.03, 1.0),
              std::exp(-9 * 0.1), 1e-12);
}

TEST(Visibility, ADepthOfUnknownSpaceLetsAViewThroughUnseenAirSeeTheFruitlet) {
  const DualMap map(region());  // nothing observed; 35 cm from the fruitlet
  VisibilityOptions o = fine();
  const Pose view = lookAt(kEye, kFruitlet);
  // All 35 cm of unknown space hide it; 1 cm of canopy in front of it lets
  // through exp(-1 cm / 3 cm), up to the voxels the last 1 cm only enters:
  // four or five 3 mm voxels, as the rays run nearly along y.
  EXPECT_LT(visibleFraction(map, camera(), view, kSphere, o), 1e-4);
  o.unknown_depth = 0.01;
  const double v = visibleFraction(map, camera(), view, kSphere, o);
  EXPECT_GT(v, std::exp(-0.02 / 0.03) - 1e-9);
  EXPECT_LT(v, std::exp(-0.01 / 0.03) + 1e-9);
}

}  // namespace
}  // namespace fvp
