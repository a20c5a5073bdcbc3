// The options structs of perception, robot, map and planning check themselves
// (validate()): the defaults pass, and a field past its documented limit is
// named in the error.
#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/map/visibility.hpp>
#include <fvp/perception/point_cloud.hpp>
#include <fvp/perception/segmentation.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <fvp/robot/motion_planner.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <limits>
#include <string>

#include "../common/expect_refused.hpp"

namespace fvp {
namespace {

using test::expectRefused;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OptionsValidate, DefaultsPass) {
  EXPECT_NO_THROW(TargetOptions{}.validate());
  EXPECT_NO_THROW(SegmentationOptions{}.validate());
  EXPECT_NO_THROW(CloudOptions{}.validate());
  EXPECT_NO_THROW(PlanOptions{}.validate());
  EXPECT_NO_THROW(WorkspaceOptions{}.validate());
  EXPECT_NO_THROW(TrackerOptions{}.validate());
  EXPECT_NO_THROW(VisibilityOptions{}.validate());
}

TEST(OptionsValidate, EachFieldPastItsLimitIsNamed) {
  expectRefused(
      SegmentationOptions{}, [](auto& o) { o.dbscan_min_samples = 0; }, "dbscan_min_samples");
  expectRefused(
      CloudOptions{}, [](auto& o) { o.stride = 0; }, "stride");
  expectRefused(
      TargetOptions{}, [](auto& o) { o.tag.decimate = 0.5; }, "decimate");
  expectRefused(
      TargetOptions{}, [](auto& o) { o.sphere.default_radius = kInf; }, "default_radius");
  expectRefused(
      TargetOptions{}, [](auto& o) { o.tag_id = -2; }, "tag_id");
  expectRefused(
      PlanOptions{}, [](auto& o) { o.time_limit = 0; }, "time_limit");
  expectRefused(
      PlanOptions{}, [](auto& o) { o.ik.slider_samples = 0; }, "slider_samples");
  expectRefused(
      WorkspaceOptions{}, [](auto& o) { o.resolution = 1e-6; }, "resolution");
  // max_radius below min_radius leaves no radius to clamp to.
  expectRefused(
      TrackerOptions{}, [](auto& o) { o.max_radius = 0.001; }, "max_radius");
  expectRefused(
      VisibilityOptions{}, [](auto& o) { o.surface_samples = 0; }, "surface_samples");
}

TEST(OptionsValidate, TheTrackerChecksOnConstruction) {
  TrackerOptions bad;
  bad.gate = -1;
  EXPECT_THROW(FruitletTracker{bad}, Error);
}

}  // namespace
}  // namespace fvp
