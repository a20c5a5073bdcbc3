// Planning benchmarks: candidate sampling and one full proposal round
// (frontiers, sampling, IG, utility) of FVP and SM-FVP-HR on a synthetic map.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fvp/planning/fibonacci.hpp>
#include <fvp/planning/utility_heap.hpp>
#include <fvp/planning/viewpoint_planner.hpp>

namespace {

fvp::AttentionRegion region() {
  fvp::AttentionRegion r;
  r.center = Eigen::Vector3d(0, 0, 1.2);
  r.radius = 0.06;
  return r;
}

/// A scan of five 12 mm fruitlets (ROI) before a leaf wall, from 0.4 m.
fvp::DualMap observedMap(fvp::MapMode mode) {
  fvp::MapConfig config;
  config.mode = mode;
  fvp::DualMap map(region(), config);
  fvp::LabeledCloud cloud;
  cloud.origin = region().center + Eigen::Vector3d(0, -0.4, 0);
  const Eigen::Vector3d centres[] = {
      {0, 0, 0}, {0.02, 0, 0.01}, {-0.02, 0.005, 0}, {0.01, 0.01, -0.02}, {-0.01, -0.01, 0.02}};
  for (const auto& c : centres)
    for (double a = -1.5; a <= 1.5; a += 0.05)
      for (double b = -1.5; b <= 1.5; b += 0.05) {
        const Eigen::Vector3d d(std::sin(a) * std::cos(b), -std::cos(a) * std::cos(b), std::sin(b));
        cloud.points.push_back(region().center + c + 0.006 * d);
        cloud.roi.push_back(1);
      }
  for (double x = -0.3; x <= 0.3; x += 0.005)
    for (double z = -0.3; z <= 0.3; z += 0.005) {
      cloud.points.push_back(region().center + Eigen::Vector3d(x, 0.05, z));
      cloud.roi.push_back(0);
    }
  map.insert(cloud);
  return map;
}

void BM_FibonacciCap(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(
        fvp::fibonacciCap(static_cast<int>(state.range(0)), Eigen::Vector3d(0, -1, 0), 1.0, 0.3));
}
BENCHMARK(BM_FibonacciCap)->Arg(8)->Arg(128);

void BM_UtilityHeapRank(benchmark::State& state) {
  std::vector<fvp::Candidate> candidates(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates[i].utility = std::sin(double(i));
    candidates[i].index = static_cast<int>(i);
  }
  for (auto _ : state) benchmark::DoNotOptimize(fvp::rankCandidates(candidates));
}
BENCHMARK(BM_UtilityHeapRank)->Arg(128);

void proposalRound(benchmark::State& state, fvp::MapMode mode) {
  const fvp::DualMap map = observedMap(mode);
  fvp::PlannerConfig config;  // FVP defaults: 16 targets x 8 points, 32x24 rays
  config.map.mode = mode;
  fvp::ViewpointPlanner planner(config, region(), Eigen::Vector3d(0, -1, 0), 1);
  const fvp::Pose current =
      fvp::lookAt(region().center + Eigen::Vector3d(0, -0.4, 0), region().center);
  const fvp::StereoCamera camera = fvp::StereoCamera::fieldDefault();
  std::size_t candidates = 0;
  for (auto _ : state) {
    const fvp::ProposalRound round = planner.propose(map, camera, current, nullptr, 1);
    candidates += round.candidates.size();
  }
  state.counters["candidates/round"] =
      benchmark::Counter(double(candidates), benchmark::Counter::kAvgIterations);
}

void BM_ProposalRoundDual(benchmark::State& state) { proposalRound(state, fvp::MapMode::Dual); }
void BM_ProposalRoundSingleFine(benchmark::State& state) {
  proposalRound(state, fvp::MapMode::SingleFine);
}
void BM_ProposalRoundSingleCoarse(benchmark::State& state) {
  proposalRound(state, fvp::MapMode::SingleCoarse);
}
BENCHMARK(BM_ProposalRoundDual)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProposalRoundSingleFine)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProposalRoundSingleCoarse)->Unit(benchmark::kMillisecond);

}  // namespace
