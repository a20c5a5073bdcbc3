// Closed-loop sessions on a generated default scene at half image scale with
// --compute-time fixed (constants per compute phase), kept short for CI.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/sim/sim_session.hpp>
#include <map>
#include <memory>

namespace {

namespace fs = std::filesystem;

fvp::StereoCamera halfScaleCamera() {
  const fvp::StereoCamera c = fvp::StereoCamera::fieldDefault();
  return fvp::StereoCamera(c.fx() / 2, c.fy() / 2, (c.cx() + 0.5) / 2 - 0.5,
                           (c.cy() + 0.5) / 2 - 0.5, c.width() / 2, c.height() / 2, c.baseline());
}

// ctest runs every TEST in its own process, so each session is run lazily,
// by the first test that needs it, and the long session's checks share a TEST.
class SessionTest : public ::testing::Test {
 protected:
  static const fvp::sim::Scene& scene() {
    static const fvp::sim::Scene scene =
        fvp::sim::generateScene(fvp::sim::Topology::Spindle, fvp::sim::Foliage::Medium, 1);
    return scene;
  }
  static std::shared_ptr<const fvp::WorkspaceTree> workspace() {
    static const auto tree = std::make_shared<fvp::WorkspaceTree>(fvp::buildSessionWorkspace(
        fvp::RobotModel::load(fvp::findDataFile("robots/ur5_slider.urdf")), 150'000, 0.05, 0));
    return tree;
  }
  static fs::path root() {
    static const fs::path root = [] {
      const fs::path r = fs::path(FVP_BINARY_DIR) / "tests" / "planning_session" /
                         ::testing::UnitTest::GetInstance()->current_test_info()->name();
      fs::remove_all(r);
      return r;
    }();
    return root;
  }
  static const fvp::RunResult& run(const std::string& name, double budget) {
    static std::map<std::string, fvp::RunResult> runs;
    auto it = runs.find(name);
    if (it == runs.end())
      it = runs.emplace(name, fvp::runSession(scene(), config(name, budget))).first;
    return it->second;
  }

  static fvp::SessionConfig config(const std::string& name, double budget) {
    fvp::SessionConfig c;
    c.planner = fvp::loadPlannerConfig(fvp::findPlannerConfig("fvp"));
    c.planner.gain.rays_x = 16;  // CI: a quarter of the rays
    c.planner.gain.rays_y = 12;
    c.output = root() / name;
    c.budget_s = budget;
    c.cloud_stride = 3;  // at half scale: the density of the full-scale default
    c.compute_time = fvp::ComputeTime::Fixed;
    c.capture_latency_s = kLatency;  // CI: more views in a short budget
    c.seed = 5;
    c.camera = halfScaleCamera();
    c.workspace = workspace();
    c.threads = 2;
    return c;
  }

  static constexpr double kBudget = 30.0;
  static constexpr double kLatency = 1.0;
};

void checkUnknownVolume(const fvp::RunResult& r) {
  ASSERT_GE(r.views, 3);
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(r.attention.radius, 3);
  // Before any scan the whole sphere is unknown (up to voxelisation).
  EXPECT_NEAR(r.initial_unknown_m3, sphere, 0.03 * sphere);
  double previous = r.initial_unknown_m3;
  for (const fvp::StepRecord& s : r.steps) {
    if (s.frame < 0) continue;
    EXPECT_LE(s.unknown_m3, previous) << "step " << s.step;
    previous = s.unknown_m3;
  }
  EXPECT_DOUBLE_EQ(r.final_unknown_m3, previous);
  EXPECT_LE(r.final_unknown_m3, 0.5 * r.initial_unknown_m3);
}

void checkBudget(const fvp::RunResult& r, double budget, double latency) {
  double used = 0, largest_step = 0;
  for (const fvp::StepRecord& s : r.steps) {
    used += s.chargedSeconds();
    EXPECT_NEAR(s.budget_used_s, used, 1e-9);
    largest_step = std::max(largest_step, s.chargedSeconds());
    // Every step but the last starts with budget left.
    if (&s != &r.steps.back()) {
      EXPECT_LT(s.budget_used_s, budget);
    }
  }
  EXPECT_NEAR(r.budget_used_s, used, 1e-9);
  EXPECT_LE(r.budget_used_s, budget + largest_step);
  EXPECT_EQ(r.stop_reason, fvp::StopReason::Budget);
  // A step that captured paid for its trajectory and the capture latency.
  for (const fvp::StepRecord& s : r.steps)
    if (s.frame > 0) {
      EXPECT_GT(s.trajectory_s, 0.0);
      EXPECT_DOUBLE_EQ(s.capture_s, latency);
      EXPECT_GE(s.candidates, 1u);
      EXPECT_GE(s.attempts, 1);
    }
}

TEST_F(SessionTest, SameSeedAndFixedComputeTimeGiveTheSameRun) {
  const fvp::RunResult& a = run("a", 8.0);
  const fvp::RunResult& b = run("b", 8.0);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  EXPECT_EQ(a.views, b.views);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.budget_used_s, b.budget_used_s);
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    const fvp::StepRecord &x = a.steps[i], &y = b.steps[i];
    EXPECT_TRUE(x.pose.isApprox(y.pose, 0)) << i;
    EXPECT_EQ(x.trajectory_s, y.trajectory_s) << i;
    EXPECT_EQ(x.candidates, y.candidates) << i;
    EXPECT_EQ(x.attempts, y.attempts) << i;
    if (!std::isnan(x.unknown_m3)) {
      EXPECT_EQ(x.unknown_m3, y.unknown_m3) << i;
    }
    if (!std::isnan(x.ig)) {
      EXPECT_EQ(x.ig, y.ig) << i;
    }
  }
}

void checkFolder(const fvp::RunResult& r) {
  const fvp::CaptureFolder capture = fvp::CaptureFolder::open(r.output);
  EXPECT_NO_THROW(capture.validate(
      {fvp::Stream::LeftImage, fvp::Stream::Disparity, fvp::Stream::Mask, fvp::Stream::Pose}));
  EXPECT_EQ(static_cast<int>(capture.frames(fvp::Stream::Pose).size()), r.views);
  EXPECT_TRUE(capture.hasAttention());
  EXPECT_TRUE(capture.hasGroundTruth());
  for (const char* f :
       {"run.csv", "coarse.bt", "fine.ot", "map.yaml", "planner.yaml", "session.yaml"})
    EXPECT_TRUE(fs::exists(capture.file(f))) << f;
  const auto rows = fvp::readRunCsv(capture.file("run.csv"));
  ASSERT_EQ(rows.size(), r.steps.size());
  // Every captured pose is the robot's camera pose, looking at the region.
  for (const fvp::StepRecord& s : rows) {
    if (s.frame < 0) continue;
    const fvp::Pose p = capture.pose(s.frame);
    EXPECT_TRUE(p.translation().isApprox(s.pose.translation(), 1e-9));
    const Eigen::Vector3d to_center = r.attention.center - p.translation();
    EXPECT_GT(p.linear().col(2).dot(to_center.normalized()), std::cos(0.35)) << s.step;
  }
}

TEST_F(SessionTest, DefaultSceneHalvesTheUnknownVolumeWithinTheBudget) {
  const fvp::RunResult& r = run("long", kBudget);
  {
    SCOPED_TRACE("unknown volume");
    checkUnknownVolume(r);
  }
  {
    SCOPED_TRACE("budget");
    checkBudget(r, kBudget, kLatency);
  }
  {
    SCOPED_TRACE("capture folder");
    checkFolder(r);
  }
  // A second session into the same folder is refused.
  EXPECT_THROW(fvp::runSession(scene(), config("long", 1.0)), fvp::Error);
}

TEST(SessionSettings, DisparityCountCoversTheNearestDepth) {
  const fvp::StereoCamera field = fvp::StereoCamera::fieldDefault();
  EXPECT_EQ(fvp::disparitiesForDepth(field, 0.37), 320);  // the reference
  // RVP sees its target from 0.3 m: 104.4 / 0.27 = 387 -> 400.
  EXPECT_EQ(fvp::disparitiesForDepth(field, 0.27), 400);
  const int half = fvp::disparitiesForDepth(halfScaleCamera(), 0.37);
  EXPECT_EQ(half % 16, 0);
  EXPECT_GE(half, 0.5 * field.fx() * field.baseline() / 0.37);
}

}  // namespace
