// Rendering speed: the closed loop renders dozens of stereo pairs per trial.
#include <benchmark/benchmark.h>

#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>

namespace {

using namespace fvp::sim;

// Closed-loop settings (wind, noise, antialiasing, no truth, one reused
// StereoFrame) unless `truth`: then truth images and a fresh frame each time.
void renderPair(benchmark::State& state, Foliage foliage, bool antialias, bool truth) {
  const Scene scene = generateScene(Topology::Spindle, foliage, 1);
  Renderer renderer(scene);
  const fvp::StereoCamera camera = fvp::StereoCamera::fieldDefault();
  RenderOptions options;
  options.antialias = antialias;
  options.truth = truth;
  fvp::Rng rng(7);
  const fvp::Pose pose = frontalView(scene, 0.35);
  StereoFrame frame;
  for (auto _ : state) {
    if (truth) {
      frame = renderer.render(camera, pose, options, rng);
    } else {
      renderer.render(camera, pose, options, rng, frame);
    }
    benchmark::DoNotOptimize(frame.left.data);
  }
  state.SetLabel("1440x1080 stereo pair, " + toString(foliage) + " foliage" +
                 (antialias ? "" : ", no antialiasing") + (truth ? ", with truth" : ""));
}

void BM_RenderStereoPairMedium(benchmark::State& s) { renderPair(s, Foliage::Medium, true, false); }
void BM_RenderStereoPairHigh(benchmark::State& s) { renderPair(s, Foliage::High, true, false); }
void BM_RenderStereoPairMediumNoAA(benchmark::State& s) {
  renderPair(s, Foliage::Medium, false, false);
}
void BM_RenderStereoPairMediumWithTruth(benchmark::State& s) {
  renderPair(s, Foliage::Medium, true, true);
}

void BM_BuildRenderer(benchmark::State& state) {
  const Scene scene = generateScene(Topology::CentralLeader, Foliage::High, 1);
  for (auto _ : state) {
    Renderer renderer(scene);
    benchmark::DoNotOptimize(&renderer);
  }
}

void BM_GenerateScene(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(generateScene(Topology::Spindle, Foliage::High, ++seed));
}

}  // namespace

BENCHMARK(BM_RenderStereoPairMedium)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_RenderStereoPairHigh)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_RenderStereoPairMediumWithTruth)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_RenderStereoPairMediumNoAA)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_BuildRenderer)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_GenerateScene)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
