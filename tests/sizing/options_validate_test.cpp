// Each sizing options struct checks itself (validate()) before any work: the
// defaults pass, and a field set past its documented limit is named in the error.
#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/sizing/metrics.hpp>
#include <fvp/sizing/pipeline.hpp>
#include <limits>
#include <string>

#include "../common/expect_refused.hpp"

namespace fvp {
namespace {

using test::expectRefused;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(SizingOptionsValidate, DefaultsPass) {
  EXPECT_NO_THROW(SizingOptions{}.validate());
  EXPECT_NO_THROW(MatchOptions{}.validate());
}

TEST(SizingOptionsValidate, EachFieldPastItsLimitIsNamed) {
  expectRefused(
      AssociationOptions{}, [](auto& o) { o.tau = 0; }, "tau");
  expectRefused(
      AssociationOptions{}, [](auto& o) { o.min_cluster = 0; }, "min_cluster");
  expectRefused(
      RegistrationOptions{}, [](auto& o) { o.scale = kNan; }, "scale");
  expectRefused(
      RegistrationOptions{}, [](auto& o) { o.refine_scale = -1.0; }, "refine_scale");
  expectRefused(
      RegistrationOptions{}, [](auto& o) { o.fixed_frame = -2; }, "fixed_frame");
  expectRefused(
      EllipseOptions{}, [](auto& o) { o.min_pixels = 0; }, "min_pixels");
  expectRefused(
      EllipseOptions{}, [](auto& o) { o.partial.min_free = 1.5; }, "min_free");
  expectRefused(
      FinalSizeOptions{}, [](auto& o) { o.min_aspect = 2; }, "min_aspect");
  expectRefused(
      FinalSizeOptions{}, [](auto& o) { o.outlier_mads = -1; }, "outlier_mads");
  expectRefused(
      MatchOptions{}, [](auto& o) { o.gate = kNan; }, "gate");
  // A nested struct's field is named through the whole.
  expectRefused(
      SizingOptions{}, [](auto& o) { o.centroids.min_valid_fraction = 2; }, "min_valid_fraction");
}

TEST(SizingOptionsValidate, TheAlgorithmChecksBeforeWorking) {
  AssociationOptions bad;
  bad.tau = -0.001;
  EXPECT_THROW(associate({}, bad), Error);
}

}  // namespace
}  // namespace fvp
