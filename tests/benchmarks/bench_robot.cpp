// Robot speed: IK, collision checks and plans are in the planner's loop (every
// candidate viewpoint that reaches the top of the utility heap is IK-solved and
// planned to), so their cost is part of the two-minute time budget.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdlib>
#include <filesystem>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <fvp/robot/motion_planner.hpp>
#include <fvp/robot/robot_model.hpp>
#include <fvp/robot/ur5_ik.hpp>

namespace {

constexpr double kPi = 3.14159265358979323846;

// The URDF beside this source file's repository (FVP_URDF overrides).
std::filesystem::path urdfPath() {
  if (const char* path = std::getenv("FVP_URDF")) return path;
  return std::filesystem::path(__FILE__).parent_path() / "../../data/robots/ur5_slider.urdf";
}

const fvp::RobotModel& robot() {
  static const fvp::RobotModel model = fvp::RobotModel::load(urdfPath());
  return model;
}

fvp::JointVector ready(double pan) {
  fvp::JointVector q;
  q << 0.0, pan, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0.0;
  return q;
}

// A canopy-like coarse map: 1 cm voxels, 3 % of them occupied, in a slab
// 0.3 m deep, 2 m wide and 1.5 m high, 0.7 m in front of the robot (+y).
std::shared_ptr<octomap::OcTree> canopy() {
  auto tree = std::make_shared<octomap::OcTree>(0.01);
  fvp::Rng rng(3);
  for (double x = -1.0; x < 1.0; x += 0.01)
    for (double y = 0.7; y < 1.0; y += 0.01)
      for (double z = 0.3; z < 1.8; z += 0.01)
        if (rng.uniform() < 0.03) tree->updateNode(x, y, z, true, true);
  tree->updateInnerOccupancy();
  return tree;
}

std::vector<fvp::JointVector> freeConfigurations(int count) {
  fvp::CollisionChecker checker(robot());
  fvp::Rng rng(1);
  std::vector<fvp::JointVector> out;
  while (static_cast<int>(out.size()) < count) {
    const fvp::JointVector q = robot().randomConfiguration(rng);
    if (!checker.inCollision(q)) out.push_back(q);
  }
  return out;
}

void BM_ForwardKinematicsCamera(benchmark::State& state) {
  const auto configs = freeConfigurations(256);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(robot().cameraPose(configs[i++ % configs.size()]));
}
BENCHMARK(BM_ForwardKinematicsCamera);

void BM_Ur5AnalyticIk(benchmark::State& state) {
  std::vector<fvp::Pose> targets;
  for (const auto& q : freeConfigurations(256))
    targets.push_back(fvp::ur5ForwardKinematics(q.tail<6>()));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(fvp::ur5InverseKinematics(targets[i++ % targets.size()]));
  state.SetLabel("all solutions (up to 8) of the arm alone");
}
BENCHMARK(BM_Ur5AnalyticIk);

void BM_CameraIkSliderSearch(benchmark::State& state) {
  const fvp::InverseKinematics ik(robot());
  std::vector<fvp::Pose> targets;
  for (const auto& q : freeConfigurations(256)) targets.push_back(robot().cameraPose(q));
  fvp::IkOptions options;
  options.check_collisions = false;
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(ik.solveAll(targets[i++ % targets.size()], ready(0), options));
  state.SetLabel("41 slider positions + current, sorted, no collision checks");
}
BENCHMARK(BM_CameraIkSliderSearch);

void BM_CameraIkNearestCollisionFree(benchmark::State& state) {
  const fvp::InverseKinematics ik(robot());
  fvp::CollisionChecker checker(robot());
  checker.setEnvironment(canopy());
  // Viewpoints 0.35-0.5 m in front of the canopy, looking into it.
  fvp::Rng rng(4);
  std::vector<fvp::Pose> targets;
  for (int k = 0; k < 64; ++k) {
    const Eigen::Vector3d at(rng.uniform(-0.5, 0.5), 0.8, rng.uniform(0.5, 1.0));
    const Eigen::Vector3d eye =
        at +
        Eigen::Vector3d(rng.uniform(-0.2, 0.2), -rng.uniform(0.35, 0.5), rng.uniform(-0.2, 0.2));
    targets.push_back(fvp::lookAt(eye, at));
  }
  std::size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    ok += ik.solve(targets[i++ % targets.size()], ready(0), &checker).ok();
    ++n;
  }
  state.SetLabel("canopy map, " + std::to_string(100 * ok / std::max<std::size_t>(n, 1)) +
                 "% solved");
}
BENCHMARK(BM_CameraIkNearestCollisionFree)->Unit(benchmark::kMicrosecond);

void BM_SelfCollisionCheck(benchmark::State& state) {
  fvp::CollisionChecker checker(robot());
  checker.setGroundPlane(std::nullopt);
  fvp::Rng rng(2);
  std::vector<fvp::JointVector> configs;
  for (int k = 0; k < 1024; ++k) configs.push_back(robot().randomConfiguration(rng));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(checker.selfCollision(configs[i++ % configs.size()]));
  state.SetLabel("uniform random joints, " + std::to_string(checker.selfPairs().size()) +
                 " link pairs");
}
BENCHMARK(BM_SelfCollisionCheck);

void BM_FullCollisionCheckCanopy(benchmark::State& state) {
  fvp::CollisionChecker checker(robot());
  checker.setEnvironment(canopy());
  const auto configs = freeConfigurations(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.inCollision(configs[i++ % configs.size()]));
  state.SetLabel("self + ground + 1 cm canopy octree");
}
BENCHMARK(BM_FullCollisionCheckCanopy);

void BM_PlanAroundPillar(benchmark::State& state) {
  fvp::CollisionChecker checker(robot());
  const Eigen::Vector3d c = robot().cameraPose(ready(0.0)).translation();
  auto tree = std::make_shared<octomap::OcTree>(0.01);
  for (double x = c.x() - 0.06; x <= c.x() + 0.06; x += 0.01)
    for (double y = c.y() - 0.06; y <= c.y() + 0.06; y += 0.01)
      for (double z = c.z() - 0.25; z <= c.z() + 0.15; z += 0.01) tree->updateNode(x, y, z, true);
  checker.setEnvironment(tree);
  const fvp::MotionPlanner planner(checker);
  fvp::PlanOptions options;
  options.time_limit = 5.0;
  std::uint64_t seed = 0;
  double duration = 0.0;
  int ok = 0, n = 0;
  for (auto _ : state) {
    options.seed = seed++;
    const fvp::PlanResult result = planner.plan(ready(-kPi / 2), ready(kPi / 2), options);
    ok += result.ok();
    duration += result.duration();
    ++n;
  }
  state.counters["trajectory_s"] = duration / std::max(ok, 1);
  state.counters["success"] = static_cast<double>(ok) / std::max(n, 1);
  state.SetLabel("RRTConnect + shortcut + timing, pan -90 to +90 deg past a pillar");
}
BENCHMARK(BM_PlanAroundPillar)->Unit(benchmark::kMillisecond);

void BM_PlanToViewpointCanopy(benchmark::State& state) {
  fvp::CollisionChecker checker(robot());
  checker.setEnvironment(canopy());
  const fvp::MotionPlanner planner(checker);
  fvp::Rng rng(6);
  std::vector<fvp::Pose> targets;
  for (int k = 0; k < 32; ++k) {
    const Eigen::Vector3d at(rng.uniform(-0.5, 0.5), 0.8, rng.uniform(0.5, 1.0));
    targets.push_back(fvp::lookAt(at - Eigen::Vector3d(0, rng.uniform(0.35, 0.5), 0), at));
  }
  fvp::JointVector start = ready(0.0);
  fvp::PlanOptions options;
  options.time_limit = 2.0;
  std::size_t i = 0;
  int ok = 0, n = 0;
  double duration = 0.0;
  for (auto _ : state) {
    const fvp::PlanResult result =
        planner.planToPose(start, targets[i++ % targets.size()], options);
    if (result.ok()) {
      ++ok;
      duration += result.duration();
      start = result.trajectory.waypoints().back();  // move on from there, as the loop does
    }
    ++n;
  }
  state.counters["trajectory_s"] = duration / std::max(ok, 1);
  state.counters["success"] = static_cast<double>(ok) / std::max(n, 1);
  state.SetLabel("IK + plan from the last viewpoint to the next, canopy map");
}
BENCHMARK(BM_PlanToViewpointCanopy)->Unit(benchmark::kMillisecond);

}  // namespace
