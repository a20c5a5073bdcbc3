// Dual map against single maps on one realistic frame: a 1440x1080 depth
// frame of a fruitlet cluster about 0.3 m from the camera, with leaves, a
// branch and a wall behind it, ray-cast analytically; the Attention Region is
// a 6 cm sphere around the cluster. Every variant integrates the same points
// and evaluates the same candidate viewpoint with the same rays.
//
// Rows: dual (the dense dual map), single_fine (plain OctoMap: one 3 mm
// octomap::OcTree, insertPointCloud, and an IG walk over computeRayKeys and
// search), single_fine_fvp and single_coarse (fvp's single-map ablations, one
// ROI octree). EvaluateViewpoint reports s_per_voxel: CPU time per voxel
// visited.
//
//   build/release/tests/benchmarks/fvp_bench_map --benchmark_repetitions=3

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/information_gain.hpp>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "../map/test_scenes.hpp"

namespace fvp {
namespace {

const Eigen::Vector3d kCluster(0.62, 0.05, 1.21);  // world frame (z up)
const Eigen::Vector3d kEye = kCluster + Eigen::Vector3d(-0.29, -0.06, 0.04);

struct Sphere {
  Eigen::Vector3d center;
  double radius;
};
struct Disc {
  Eigen::Vector3d center, normal;
  double radius;
};
struct Cylinder {
  Eigen::Vector3d a, axis;  // axis unit
  double length, radius;
};

/// The scene, in world coordinates.
struct Scene {
  std::vector<Sphere> fruitlets;
  std::vector<Disc> leaves;
  std::vector<Cylinder> branches;
  Eigen::Vector3d wall_point, wall_normal;
};

Scene makeScene() {
  Scene s;
  Rng rng(2024);
  const Eigen::Vector3d view = (kCluster - kEye).normalized();
  // Six fruitlets of 7-14 mm around the cluster centre.
  for (int i = 0; i < 6; ++i) {
    s.fruitlets.push_back(
        {kCluster + rng.unitVector() * rng.uniform(0.008, 0.022), 0.5 * rng.uniform(0.007, 0.014)});
  }
  // Leaves behind and beside the cluster, 0.02-0.25 m further from the camera.
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d offset =
        view * rng.uniform(0.02, 0.25) + rng.unitVector() * rng.uniform(0.02, 0.16);
    s.leaves.push_back({kCluster + offset, (rng.unitVector() - 0.8 * view).normalized(),
                        rng.uniform(0.02, 0.045)});
  }
  // A branch the cluster grows from and two side branches.
  s.branches.push_back(
      {kCluster + Eigen::Vector3d(-0.3, 0.04, 0.05), Eigen::Vector3d::UnitX(), 0.8, 0.009});
  s.branches.push_back({kCluster + view * 0.12 + Eigen::Vector3d(0, -0.2, -0.1),
                        Eigen::Vector3d(0, 0.8, 0.6).normalized(), 0.5, 0.006});
  s.branches.push_back({kCluster + view * 0.2 + Eigen::Vector3d(0, 0.1, -0.3),
                        Eigen::Vector3d::UnitZ(), 0.6, 0.012});
  s.wall_point = kEye + view * 0.57;
  s.wall_normal = -view;
  return s;
}

std::optional<double> hitSphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                const Sphere& s) {
  const Eigen::Vector3d oc = o - s.center;
  const double b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t > 0 ? std::optional<double>(t) : std::nullopt;
}

std::optional<double> hitDisc(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Disc& l) {
  const double denom = d.dot(l.normal);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = (l.center - o).dot(l.normal) / denom;
  if (t <= 0 || (o + t * d - l.center).squaredNorm() > l.radius * l.radius) return std::nullopt;
  return t;
}

std::optional<double> hitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                  const Cylinder& c) {
  const Eigen::Vector3d oa = o - c.a;
  const Eigen::Vector3d dp = d - d.dot(c.axis) * c.axis, op = oa - oa.dot(c.axis) * c.axis;
  const double A = dp.squaredNorm(), B = dp.dot(op), C = op.squaredNorm() - c.radius * c.radius;
  const double disc = B * B - A * C;
  if (A < 1e-12 || disc < 0) return std::nullopt;
  const double t = (-B - std::sqrt(disc)) / A;
  const double along = (oa + t * d).dot(c.axis);
  if (t <= 0 || along < 0 || along > c.length) return std::nullopt;
  return t;
}

/// One frame: every pixel's ray-cast point, ROI on fruitlets, points past
/// 0.6 m dropped (as perception's cloud does).
const LabeledCloud& frame() {
  static const LabeledCloud cloud = [] {
    const Scene scene = makeScene();
    const StereoCamera camera = StereoCamera::fieldDefault();
    const Pose pose = lookAt(kEye, kCluster);
    LabeledCloud out;
    out.origin = pose.translation();
    for (int v = 0; v < camera.height(); ++v) {
      for (int u = 0; u < camera.width(); ++u) {
        const Eigen::Vector3d d = pose.linear() * camera.ray(u, v);
        double best = std::numeric_limits<double>::infinity();
        bool roi = false;
        const auto consider = [&](std::optional<double> t, bool is_roi) {
          if (t && *t < best) {
            best = *t;
            roi = is_roi;
          }
        };
        for (const Sphere& s : scene.fruitlets) consider(hitSphere(out.origin, d, s), true);
        for (const Disc& l : scene.leaves) consider(hitDisc(out.origin, d, l), false);
        for (const Cylinder& c : scene.branches) consider(hitCylinder(out.origin, d, c), false);
        consider(hitDisc(out.origin, d, {scene.wall_point, scene.wall_normal, 10.0}), false);
        if (best > 0.6) continue;
        out.points.push_back(out.origin + best * d);
        out.roi.push_back(roi ? 1 : 0);
      }
    }
    return out;
  }();
  return cloud;
}

AttentionRegion attention() {
  AttentionRegion region;
  region.center = kCluster;
  region.radius = 0.06;
  return region;
}

MapConfig configFor(MapMode mode) {
  MapConfig config;
  config.mode = mode;  // 1 cm coarse, 3 mm fine
  return config;
}

constexpr double kFine = 0.003;

std::unique_ptr<octomap::OcTree> plainFineTree(const octomap::Pointcloud& points,
                                               const Eigen::Vector3d& origin) {
  auto tree = std::make_unique<octomap::OcTree>(kFine);
  tree->insertPointCloud(points, test::toOctomap(origin), configFor(MapMode::SingleFine).max_range);
  return tree;
}

/// The information gain of a pose over a plain OctoMap tree, as a user of
/// OctoMap would write it: computeRayKeys to the ray's end, search each key,
/// stop after the first occupied voxel.
ViewpointGain plainGain(const octomap::OcTree& tree, const AttentionRegion& region,
                        const std::vector<Eigen::Vector3d>& rays, const Pose& pose,
                        double max_range) {
  ViewpointGain gain;
  octomap::KeyRay keys;
  const Eigen::Vector3d origin = pose.translation();
  double attention_sum = 0, unknown_sum = 0;
  for (const Eigen::Vector3d& r : rays) {
    const Eigen::Vector3d end = origin + max_range * (pose.linear() * r).normalized();
    if (!tree.computeRayKeys(test::toOctomap(origin), test::toOctomap(end), keys)) continue;
    std::size_t n = 0, unknown = 0, attention = 0, unknown_attention = 0;
    for (const octomap::OcTreeKey& key : keys) {
      const octomap::OcTreeNode* node = tree.search(key);
      const VoxelState s = node ? classifyLogOdds(node->getLogOdds()) : VoxelState::Unknown;
      const octomap::point3d c = tree.keyToCoord(key);
      const bool in = region.contains(Eigen::Vector3d(c.x(), c.y(), c.z()));
      ++n;
      unknown += s == VoxelState::Unknown;
      attention += in;
      unknown_attention += in && s == VoxelState::Unknown;
      if (s == VoxelState::Occupied) break;
    }
    if (attention > 0) attention_sum += static_cast<double>(unknown_attention) / attention;
    if (n > 0) unknown_sum += static_cast<double>(unknown) / n;
    gain.voxels += n;
    gain.unknown_voxels += unknown;
  }
  gain.rays = rays.size();
  gain.attention = attention_sum / static_cast<double>(rays.size());
  gain.unknown = unknown_sum / static_cast<double>(rays.size());
  return gain;
}

void BM_IntegrateFramePlainOctoMap(benchmark::State& state) {
  const LabeledCloud& cloud = frame();
  const octomap::Pointcloud points = test::toOctomap(cloud);
  for (auto _ : state) {
    const auto tree = plainFineTree(points, cloud.origin);
    benchmark::DoNotOptimize(tree->size());
  }
  state.counters["points"] = static_cast<double>(cloud.points.size());
}

void BM_IntegrateFrame(benchmark::State& state, MapMode mode) {
  const LabeledCloud& cloud = frame();
  for (auto _ : state) {
    DualMap map(attention(), configFor(mode));
    map.insert(cloud);
    benchmark::DoNotOptimize(map.roiTree().size());
  }
  state.counters["points"] = static_cast<double>(cloud.points.size());
}

/// The map after the frame, built once per mode.
const DualMap& integratedMap(MapMode mode) {
  static std::map<MapMode, std::unique_ptr<DualMap>> maps;
  auto& map = maps[mode];
  if (!map) {
    map = std::make_unique<DualMap>(attention(), configFor(mode));
    map->insert(frame());
  }
  return *map;
}

/// A candidate 0.3 m from the cluster, 60 degrees around it from the first view.
Pose candidatePose() {
  const Eigen::Vector3d first = kEye - kCluster;
  const Eigen::Vector3d around = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitZ()) * first;
  return lookAt(kCluster + around, kCluster);
}

void reportGain(benchmark::State& state, const ViewpointGain& gain) {
  state.counters["rays"] = static_cast<double>(gain.rays);
  state.counters["voxels"] = static_cast<double>(gain.voxels);
  state.counters["unknown_voxels"] = static_cast<double>(gain.unknown_voxels);
  state.counters["ig_attention"] = gain.attention;
  state.counters["ig_unknown"] = gain.unknown;
  state.counters["s_per_voxel"] = benchmark::Counter(
      static_cast<double>(gain.voxels),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_EvaluateViewpointPlainOctoMap(benchmark::State& state) {
  const LabeledCloud& cloud = frame();
  const auto tree = plainFineTree(test::toOctomap(cloud), cloud.origin);
  const std::vector<Eigen::Vector3d> rays =
      cameraRayGrid(StereoCamera::fieldDefault(), GainConfig{});
  const Pose candidate = candidatePose();
  ViewpointGain gain;
  for (auto _ : state) {
    gain = plainGain(*tree, attention(), rays, candidate, GainConfig{}.max_range);
    double sink = gain.attention + gain.unknown;
    benchmark::DoNotOptimize(sink);
  }
  reportGain(state, gain);
}

void BM_EvaluateViewpoint(benchmark::State& state, MapMode mode) {
  const DualMap& map = integratedMap(mode);
  const StereoCamera camera = StereoCamera::fieldDefault();
  const Pose candidate = candidatePose();
  const GainConfig config;  // 32 x 24 rays, 0.6 m
  ViewpointGain gain;
  for (auto _ : state) {
    gain = evaluateViewpoint(map, camera, candidate, config);
    // DoNotOptimize on a sink, not on gain: its "+r" constraint can clobber a
    // double in place with this Google Benchmark and GCC.
    double sink = gain.attention + gain.unknown;
    benchmark::DoNotOptimize(sink);
  }
  reportGain(state, gain);
}

BENCHMARK_CAPTURE(BM_IntegrateFrame, dual, MapMode::Dual)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IntegrateFramePlainOctoMap)
    ->Name("BM_IntegrateFrame/single_fine")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IntegrateFrame, single_fine_fvp, MapMode::SingleFine)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IntegrateFrame, single_coarse, MapMode::SingleCoarse)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EvaluateViewpoint, dual, MapMode::Dual)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateViewpointPlainOctoMap)
    ->Name("BM_EvaluateViewpoint/single_fine")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EvaluateViewpoint, single_fine_fvp, MapMode::SingleFine)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EvaluateViewpoint, single_coarse, MapMode::SingleCoarse)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fvp
