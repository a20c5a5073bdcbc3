// Perception speed on field-camera-sized inputs (1440x1080).
#include <benchmark/benchmark.h>

#include <fvp/core/rng.hpp>
#include <fvp/perception/dbscan.hpp>
#include <fvp/perception/disparity.hpp>
#include <fvp/perception/point_cloud.hpp>
#include <fvp/perception/segmentation.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <opencv2/imgproc.hpp>

namespace {

const fvp::StereoCamera kCamera = fvp::StereoCamera::fieldDefault();

// Fruitlet-like blobs: n points on 12 mm spheres, clusters of 5 spheres.
std::vector<Eigen::Vector3d> fruitletPoints(int n) {
  fvp::Rng rng(1);
  std::vector<Eigen::Vector3d> points;
  const int spheres = std::max(n / 2500, 1);
  for (int s = 0; s < spheres; ++s) {
    const Eigen::Vector3d centre(0.03 * (s % 5) + 0.2 * (s / 5), 0.0, 0.4);
    for (int i = 0; i < n / spheres; ++i) points.push_back(centre + 0.006 * rng.unitVector());
  }
  return points;
}

void BM_Dbscan(benchmark::State& state) {
  const auto points = fruitletPoints(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(fvp::dbscan(points, 0.01, 20));
  state.SetItemsProcessed(state.iterations() * points.size());
}
BENCHMARK(BM_Dbscan)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond);

// A textured stereo pair with a fronto-parallel plane at disparity 250.
struct Pair {
  cv::Mat left, right;
};
const Pair& texturedPair() {
  static const Pair pair = [] {
    fvp::Rng rng(2);
    cv::Mat tex(kCamera.height(), kCamera.width() + 300, CV_8UC3);
    for (int v = 0; v < tex.rows; ++v)
      for (int u = 0; u < tex.cols; ++u)
        tex.at<cv::Vec3b>(v, u) =
            cv::Vec3b(rng.integer(20, 235), rng.integer(20, 235), rng.integer(20, 235));
    cv::GaussianBlur(tex, tex, cv::Size(0, 0), 1.0);
    Pair p;
    p.left = tex(cv::Rect(0, 0, kCamera.width(), kCamera.height())).clone();
    p.right = tex(cv::Rect(250, 0, kCamera.width(), kCamera.height())).clone();
    return p;
  }();
  return pair;
}

void BM_Sgbm(benchmark::State& state) {
  const Pair& pair = texturedPair();
  fvp::SgbmOptions options = fvp::sgbmOptionsFor(kCamera);
  options.mode = static_cast<fvp::SgbmOptions::Mode>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(fvp::computeDisparity(pair.left, pair.right, options));
}
BENCHMARK(BM_Sgbm)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);  // SGBM, 3-way

// Discs of palette colours on a leaf-green image at 0.4 m.
void BM_Segment(benchmark::State& state) {
  cv::Mat image(kCamera.height(), kCamera.width(), CV_8UC3, cv::Scalar(40, 140, 60));
  cv::Mat disparity(image.size(), CV_32FC1, cv::Scalar(kCamera.disparityFromDepth(0.6)));
  const cv::Scalar colours[] = {{255, 100, 255}, {255, 40, 40}, {67, 140, 255}, {39, 39, 253}};
  for (int k = 0; k < 20; ++k) {
    const cv::Point centre(300 + 50 * (k % 10), 400 + 200 * (k / 10));
    cv::circle(image, centre, 22, colours[k % 4], cv::FILLED);
    cv::circle(disparity, centre, 22, cv::Scalar(kCamera.disparityFromDepth(0.4 + 0.01 * k)),
               cv::FILLED);
  }
  for (auto _ : state) benchmark::DoNotOptimize(fvp::segmentFruitlets(image, disparity, kCamera));
}
BENCHMARK(BM_Segment)->Unit(benchmark::kMillisecond);

void BM_Cloud(benchmark::State& state) {
  cv::Mat disparity(kCamera.height(), kCamera.width(), CV_32FC1,
                    cv::Scalar(kCamera.disparityFromDepth(0.45)));
  cv::Mat mask(disparity.size(), CV_16UC1, cv::Scalar(0));
  mask(cv::Rect(600, 400, 100, 100)).setTo(1);
  fvp::CloudOptions options;
  options.stride = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        fvp::cloudFromFrame(disparity, mask, fvp::Pose::Identity(), kCamera, options));
}
BENCHMARK(BM_Cloud)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_DensityClusters(benchmark::State& state) {
  fvp::Rng rng(3);
  std::vector<Eigen::Vector3d> centroids;
  for (int i = 0; i < 30; ++i)
    centroids.emplace_back(rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1), rng.uniform(0.3, 0.5));
  for (auto _ : state) benchmark::DoNotOptimize(fvp::densityClusters(centroids));
}
BENCHMARK(BM_DensityClusters)->Unit(benchmark::kMillisecond);

}  // namespace
