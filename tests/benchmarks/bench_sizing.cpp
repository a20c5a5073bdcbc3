// Sizing benchmarks: registration, HCS association, ellipse fitting and the
// assignment, at the sizes of a simulated trial (and larger).

#include <benchmark/benchmark.h>

#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/sizing/association.hpp>
#include <fvp/sizing/ellipse.hpp>
#include <fvp/sizing/hungarian.hpp>
#include <fvp/sizing/registration.hpp>

#include "../sizing/synthetic_centroids.hpp"

namespace {

fvp::test::SyntheticOptions trial(int frames) {
  fvp::test::SyntheticOptions options;
  options.frames = frames;
  options.fruitlets = 6;
  return options;
}

void BM_Registration(benchmark::State& state) {
  const auto s = fvp::test::makeSyntheticCapture(1, trial(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(fvp::registerFrames(s.frames));
}
BENCHMARK(BM_Registration)->Arg(12)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);

void BM_Association(benchmark::State& state) {
  fvp::test::SyntheticOptions options = trial(static_cast<int>(state.range(0)));
  options.max_offset = 0;
  const auto s = fvp::test::makeSyntheticCapture(2, options);
  std::vector<fvp::AssociationNode> nodes;
  for (const auto& frame : s.frames)
    for (std::size_t c = 0; c < frame.centroids.size(); ++c)
      nodes.push_back({frame.frame, static_cast<int>(c) + 1, frame.centroids[c]});
  for (auto _ : state) benchmark::DoNotOptimize(fvp::associate(nodes));
  state.counters["nodes"] = static_cast<double>(nodes.size());
}
BENCHMARK(BM_Association)->Arg(12)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);

void BM_EllipseFullFrame(benchmark::State& state) {
  const fvp::StereoCamera camera = fvp::StereoCamera::fieldDefault();
  cv::Mat labels = cv::Mat::zeros(camera.height(), camera.width(), CV_16UC1);
  for (int k = 1; k <= 6; ++k)  // six discs of 25 px radius
    for (int row = 515; row <= 565; ++row)
      for (int col = 200 * k - 25; col <= 200 * k + 25; ++col)
        if ((row - 540) * (row - 540) + (col - 200 * k) * (col - 200 * k) <= 625)
          labels.at<std::uint16_t>(row, col) = static_cast<std::uint16_t>(k);
  const cv::Mat disparity(labels.size(), CV_32FC1, cv::Scalar(300.0f));
  for (auto _ : state)
    for (int k = 1; k <= 6; ++k)
      benchmark::DoNotOptimize(fvp::fitDetectionEllipse(labels, disparity, k, camera.baseline()));
}
BENCHMARK(BM_EllipseFullFrame)->Unit(benchmark::kMillisecond);

void BM_Assignment(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  fvp::Rng rng(3);
  Eigen::MatrixXd cost(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) cost(i, j) = rng.uniform();
  for (auto _ : state) benchmark::DoNotOptimize(fvp::minimumCostAssignment(cost));
}
BENCHMARK(BM_Assignment)->Arg(10)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
