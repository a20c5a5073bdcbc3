// A trial's prefix at budget t is the session run with budget t, frame for
// frame, when compute is charged as constants (--compute-time fixed); and a
// prefix folder is a capture folder holding exactly those frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fvp/experiment/budget_prefix.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/sim/scene.hpp>
#include <memory>

namespace fvp::experiment {
namespace fs = std::filesystem;
namespace {

StereoCamera halfScaleCamera() {
  const StereoCamera c = StereoCamera::fieldDefault();
  return StereoCamera(c.fx() / 2, c.fy() / 2, (c.cx() + 0.5) / 2 - 0.5, (c.cy() + 0.5) / 2 - 0.5,
                      c.width() / 2, c.height() / 2, c.baseline());
}

const sim::Scene& scene() {
  static const sim::Scene scene =
      sim::generateScene(sim::Topology::CentralLeader, sim::Foliage::Low, 11);
  return scene;
}

std::shared_ptr<const WorkspaceTree> workspace() {
  static const auto tree = std::make_shared<WorkspaceTree>(buildSessionWorkspace(
      RobotModel::load(findDataFile("robots/ur5_slider.urdf")), 150'000, 0.05, 0));
  return tree;
}

RunResult runAt(const std::string& planner, double budget) {
  SessionConfig c;
  c.planner = loadPlannerConfig(findPlannerConfig(planner));
  c.planner.gain.rays_x = 16;  // CI: a quarter of the rays
  c.planner.gain.rays_y = 12;
  c.output = fs::temp_directory_path() / "fvp_budget_prefix_test" /
             (planner + "-" + std::to_string(static_cast<int>(budget)));
  fs::remove_all(c.output);
  c.budget_s = budget;
  c.cloud_stride = 3;
  c.compute_time = ComputeTime::Fixed;
  c.seed = 3;
  c.camera = halfScaleCamera();
  c.workspace = workspace();
  return runSession(scene(), c);
}

std::vector<Pose> framePoses(const RunResult& run) {
  std::vector<Pose> poses;
  for (const StepRecord& step : run.steps)
    if (step.frame >= 0) poses.push_back(step.pose);
  return poses;
}

void expectPrefixesAreShorterSessions(const std::string& planner) {
  SCOPED_TRACE(planner);
  const double kLong = 75;
  const RunResult whole = runAt(planner, kLong);
  for (const double budget : {25.0, 50.0}) {
    const RunResult shorter = runAt(planner, budget);
    const std::vector<FrameId> prefix = framesWithinBudget(whole.steps, budget);
    const std::vector<Pose> expected = framePoses(shorter), all = framePoses(whole);
    ASSERT_EQ(prefix.size(), expected.size()) << "budget " << budget;
    ASSERT_LT(prefix.size(), all.size()) << "budget " << budget << ": the prefix is all frames";
    for (std::size_t i = 0; i < prefix.size(); ++i) {
      EXPECT_EQ(prefix[i], static_cast<FrameId>(i));
      EXPECT_TRUE(all[i].isApprox(expected[i], 0)) << "budget " << budget << ", frame " << i;
    }
  }
  // The prefix folder holds those frames and nothing later.
  const fs::path folder = writeBudgetPrefix(whole.output, 50.0);
  const CaptureFolder prefix = CaptureFolder::open(folder);
  EXPECT_NO_THROW(prefix.validate({Stream::LeftImage, Stream::Disparity, Stream::Mask}));
  const std::size_t frames = framesWithinBudget(whole.steps, 50.0).size();
  EXPECT_EQ(prefix.frames(Stream::Pose).size(), frames);
  EXPECT_EQ(prefixViews(folder), static_cast<int>(frames));
  EXPECT_TRUE(prefix.hasAttention());
  EXPECT_TRUE(prefix.hasGroundTruth());
  for (const FrameId id : prefix.frames(Stream::Pose))
    EXPECT_TRUE(prefix.pose(id).isApprox(CaptureFolder::open(whole.output).pose(id), 0));
}

TEST(BudgetPrefix, FvpPrefixesAreShorterSessions) { expectPrefixesAreShorterSessions("fvp"); }
TEST(BudgetPrefix, RsPrefixesAreShorterSessions) { expectPrefixesAreShorterSessions("rs"); }

TEST(BudgetPrefix, FramesWithinBudgetCountCapturedStepsOnly) {
  std::vector<StepRecord> steps(4);
  steps[0].frame = 0;
  steps[0].budget_used_s = 1;
  steps[1].frame = -1;  // planned, nothing captured
  steps[1].budget_used_s = 2;
  steps[2].frame = 1;
  steps[2].budget_used_s = 10;
  steps[3].frame = 2;
  steps[3].budget_used_s = 10.5;
  EXPECT_EQ(framesWithinBudget(steps, 0.5), std::vector<FrameId>{});
  EXPECT_EQ(framesWithinBudget(steps, 10), (std::vector<FrameId>{0, 1}));
  EXPECT_EQ(framesWithinBudget(steps, 11), (std::vector<FrameId>{0, 1, 2}));
  EXPECT_EQ(prefixFolder("t", 30).filename(), "budget-30");
  EXPECT_EQ(prefixFolder("t", 7.5).filename(), "budget-7.5");
}

}  // namespace
}  // namespace fvp::experiment
