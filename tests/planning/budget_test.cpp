#include <gtest/gtest.h>

#include <fvp/planning/budget.hpp>

namespace {

TEST(Budget, MeasuredChargesWhatWasMeasured) {
  fvp::Budget b(10.0, fvp::ComputeTime::Measured);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Sampling, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Gain, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Trajectory, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Capture, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(b.used(), 5.25);
  EXPECT_DOUBLE_EQ(b.remaining(), 4.75);
  EXPECT_FALSE(b.spent());
  b.charge(fvp::Phase::MapUpdate, 4.75);
  EXPECT_TRUE(b.spent());
  EXPECT_DOUBLE_EQ(b.used(fvp::Phase::Gain), 1.5);
}

TEST(Budget, FixedChargesConstantsForComputeOnly) {
  fvp::FixedCosts fixed;
  fixed.sampling = 0.1;
  fixed.gain = 0.2;
  fixed.motion = 0.3;
  fixed.map_update = 0.4;
  fvp::Budget b(100.0, fvp::ComputeTime::Fixed, fixed);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Sampling, 7.0), 0.1);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Gain, 7.0), 0.2);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Motion, 7.0), 0.3);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::MapUpdate, 7.0), 0.4);
  // Trajectories and captures last as long as they last, in either mode.
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Trajectory, 2.5), 2.5);
  EXPECT_DOUBLE_EQ(b.charge(fvp::Phase::Capture, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(b.used(), 4.0);
  EXPECT_DOUBLE_EQ(b.cost(fvp::Phase::Motion, 9.0), 0.3);
  EXPECT_DOUBLE_EQ(b.used(), 4.0);  // cost() does not charge
}

TEST(Budget, Names) {
  EXPECT_EQ(fvp::parseComputeTime("fixed"), fvp::ComputeTime::Fixed);
  EXPECT_EQ(fvp::parseComputeTime("measured"), fvp::ComputeTime::Measured);
  EXPECT_THROW(fvp::parseComputeTime("wall"), std::exception);
  EXPECT_STREQ(fvp::phaseName(fvp::Phase::MapUpdate), "map_update");
  EXPECT_THROW(fvp::Budget(-1.0, fvp::ComputeTime::Fixed), std::exception);
}

}  // namespace
