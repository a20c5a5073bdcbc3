// run.csv round trip: what a session records reads back exactly, a view
// chosen without a whole-view gain reads back as nan, and a run.csv written
// before the whole_gain column existed still reads, with nan in its place.

#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/planning/run_log.hpp>
#include <sstream>

#include "../io/io_test_support.hpp"

namespace fvp {
namespace {

std::vector<StepRecord> twoSteps() {
  StepRecord first;  // the initial view: no gain
  first.capture_s = 10.5;
  first.budget_used_s = 10.5;
  StepRecord second;
  second.step = 1;
  second.frame = 1;
  second.trajectory_s = 2.25;
  second.budget_used_s = 23.0;
  second.pose = Pose(Eigen::Translation3d(0.1, -0.4, 1.2));
  Candidate chosen;
  chosen.ig = 0.75;
  chosen.utility = 0.125;
  chosen.whole_gain = 1.5;
  second.setChosen(chosen);
  return {first, second};
}

TEST(RunLog, StepsReadBackAsWritten) {
  const auto file = test::scratchDir("run_log") / "run.csv";
  writeRunCsv(file, twoSteps());
  const std::vector<StepRecord> back = readRunCsv(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(std::isnan(back[0].whole_gain));
  EXPECT_TRUE(std::isnan(back[0].ig));
  EXPECT_EQ(back[1].whole_gain, 1.5);
  EXPECT_EQ(back[1].ig, 0.75);
  EXPECT_EQ(back[1].utility, 0.125);
  EXPECT_EQ(back[1].trajectory_s, 2.25);
  EXPECT_EQ(back[1].pose.translation(), Eigen::Vector3d(0.1, -0.4, 1.2));
}

TEST(RunLog, AFileWithoutTheWholeGainColumnStillReads) {
  const auto file = test::scratchDir("run_log_old") / "run.csv";
  writeRunCsv(file, twoSteps());
  // Drop the last column, as run.csv was before it had whole_gain.
  std::istringstream text(readText(file));
  std::ostringstream old;
  for (std::string line; std::getline(text, line);) old << line.substr(0, line.rfind(',')) << "\n";
  writeTextAtomic(file, old.str());
  const std::vector<StepRecord> back = readRunCsv(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(std::isnan(back[1].whole_gain));
  EXPECT_EQ(back[1].utility, 0.125);
}

}  // namespace
}  // namespace fvp
