// Ray casting and shading of stereo pairs. One primary ray per pixel gives
// colour and the exact truth; pixels on an object (or tag cell) boundary are
// re-rendered with 2x2 supersampling; then sensor noise and 8-bit output.
#include <fvp/core/error.hpp>
#include <fvp/sim/renderer.hpp>

#include "embree_scene.hpp"
#include "tag_pattern.hpp"
#include "texture.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace fvp::sim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

// Nearer than this the camera's exposure keeps surfaces at full brightness;
// beyond it the flash falls off steeply (inverse square, steepened by the
// short exposure), so the background past ~1 m is dark.
constexpr double kExposureDistance = 0.55;

struct Sample {
  Vector3f rgb = Vector3f::Zero();  // linear 0..1
  std::uint32_t key = 0;            // what was hit: 0 = nothing
  float depth = 0;                  // z in the camera frame
  int fruitlet = -1;
};

std::uint32_t mixKey(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  std::uint32_t h = 2166136261u;
  for (std::uint32_t x : {a, b, c, d}) h = (h ^ x) * 16777619u;
  return h | 1u;  // never 0
}

double falloff(double distance) {
  return distance <= kExposureDistance ? 1.0 : std::pow(kExposureDistance / distance, 4.0);
}

// Approximately standard normal from one 64-bit draw (Irwin-Hall of four
// 16-bit uniforms): cheap enough for every pixel channel.
float fastNormal(Rng& rng) {
  const std::uint64_t x = rng.next();
  const float sum = float(x & 0xffff) + float((x >> 16) & 0xffff) + float((x >> 32) & 0xffff) +
                    float(x >> 48);
  return (sum / 65535.0f - 2.0f) * 1.7320508f;
}

template <typename F>
void parallelRows(int rows, int threads, const F& body) {
  std::atomic<int> next{0};
  auto work = [&] {
    for (int r; (r = next.fetch_add(4)) < rows;)
      for (int i = r; i < std::min(rows, r + 4); ++i) body(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const Scene& s)
      : scene(s),
        embree(scene),
        tag(tagPattern(scene.tag.family, scene.tag.id)),
        world_to_tag(scene.tag.pose.inverse()) {}

  Sample shade(const Vector3d& origin, const Vector3d& dir, const Vector3d& light) const;
  void renderImage(const StereoCamera& camera, const Pose& pose, const Vector3d& light,
                   const RenderOptions& options, int threads, std::uint64_t noise_seed, int side,
                   cv::Mat& image, StereoFrame* truth) const;

  Scene scene;
  EmbreeScene embree;
  TagPattern tag;
  Pose world_to_tag;
};

Sample Renderer::Impl::shade(const Vector3d& origin, const Vector3d& dir,
                             const Vector3d& light) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = float(origin.x()), rh.ray.org_y = float(origin.y());
  rh.ray.org_z = float(origin.z());
  rh.ray.dir_x = float(dir.x()), rh.ray.dir_y = float(dir.y()), rh.ray.dir_z = float(dir.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree.top(), &context, &rh);
  Sample s;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return s;

  const unsigned instance = rh.hit.instID[0];
  const GeometryInfo& info = embree.info(instance, rh.hit.geomID);
  const int group = embree.group(instance);
  const Vector3d p = origin + double(rh.ray.tfar) * dir;
  // Texture lives in the rest frame, so it moves with a cluster in the wind.
  const Vector3d rest = group == kStatic ? p : Vector3d(p - embree.wind()[group]);
  const Vector3f r = rest.cast<float>();
  const Vector3d n = Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  const Vector3d to_light = light - p;
  const double distance = to_light.norm();
  const double cosine = std::abs(n.dot(to_light) / distance);
  const double lambert = 0.1 + 0.9 * cosine;
  const float gain = float(falloff(distance));

  unsigned object = rh.hit.primID;
  unsigned sub = 0;
  Vector3f albedo = Vector3f::Zero();
  switch (info.kind) {
    case PartKind::Bark:
      if (info.pedicel[rh.hit.primID])
        albedo = Vector3f(0.24f, 0.40f, 0.12f) *
                 (0.8f + 0.4f * solidTexture(r.x(), r.y(), r.z(), 0.001f)) * float(lambert);
      else
        albedo = Vector3f(0.32f, 0.23f, 0.16f) *
                 (0.55f + 0.9f * solidTexture(r.x(), r.y(), r.z(), 0.002f)) * float(lambert);
      break;
    case PartKind::Leaf: {
      object = rh.hit.primID / kTrianglesPerLeaf;
      const Leaf& leaf = scene.leaves[info.objects[object]];
      albedo = Vector3f(0.20f, 0.42f, 0.10f) * float(leaf.shade) *
               (0.7f + 0.6f * solidTexture(r.x(), r.y(), r.z(), 0.003f)) * float(lambert);
      break;
    }
    case PartKind::Fruitlet: {
      const Fruitlet& f = scene.fruitlets[info.objects[rh.hit.primID]];
      const auto& rgb = palette()[f.color].rgb;
      // Uniform scaling of the palette colour keeps its hue and saturation
      // exactly; shading and texture change only the brightness, mildly.
      const float v = float(0.80 + 0.18 * cosine) *
                      (0.92f + 0.08f * solidTexture(r.x(), r.y(), r.z(), 0.0012f));
      albedo = Vector3f(rgb[0], rgb[1], rgb[2]) * (v / 255.0f);
      s.fruitlet = f.id;
      break;
    }
    case PartKind::Tag: {
      const Vector3d q = world_to_tag * p;
      const double cell = scene.tag.size_m / tag.border_cells;
      const int col = std::clamp(int(std::floor(q.x() / cell + 0.5 * tag.cells)), 0, tag.cells - 1);
      const int row = std::clamp(int(std::floor(0.5 * tag.cells - q.y() / cell)), 0, tag.cells - 1);
      const bool white = tag.at(row, col);
      sub = white ? 1 : 2;
      albedo = Vector3f::Constant(white ? 0.85f : 0.05f) * float(lambert);
      break;
    }
  }
  s.rgb = albedo * gain;
  s.key = mixKey(instance, rh.hit.geomID, object, sub);
  s.depth = rh.ray.tfar;  // ray parameter; converted to z by the caller
  return s;
}

void Renderer::Impl::renderImage(const StereoCamera& camera, const Pose& pose,
                                 const Vector3d& light, const RenderOptions& options,
                                 int threads, std::uint64_t noise_seed, int side, cv::Mat& image,
                                 StereoFrame* truth) const {
  const int W = camera.width(), H = camera.height();
  const Eigen::Matrix3d R = pose.linear();
  const Vector3d origin = pose.translation();
  auto direction = [&](double u, double v) {
    return Vector3d((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(), 1.0);
  };
  std::vector<Sample> samples(std::size_t(W) * H);
  parallelRows(H, threads, [&](int v) {
    for (int u = 0; u < W; ++u) {
      const Vector3d d = direction(u, v);
      const double norm = d.norm();
      Sample s = shade(origin, R * (d / norm), light);
      s.depth = s.key ? float(double(s.depth) / norm) : 0.0f;  // ray length -> z
      samples[std::size_t(v) * W + u] = s;
    }
  });
  if (truth) {
    truth->depth = cv::Mat(H, W, CV_32FC1);
    truth->disparity = cv::Mat(H, W, CV_32FC1);
    truth->instances = cv::Mat(H, W, CV_16UC1);
    const double fb = camera.fx() * camera.baseline();
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const Sample& s = samples[std::size_t(v) * W + u];
        truth->depth.at<float>(v, u) = s.depth;
        truth->disparity.at<float>(v, u) = s.depth > 0 ? float(fb / s.depth) : 0.0f;
        truth->instances.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(s.fruitlet + 1);
      }
  }
  image = cv::Mat(H, W, CV_8UC3);
  const Rng noise_base(noise_seed);
  parallelRows(H, threads, [&](int v) {
    Rng noise = noise_base.fork(std::uint64_t(side) * H + v);
    auto* out = image.ptr<cv::Vec3b>(v);
    for (int u = 0; u < W; ++u) {
      const Sample& s = samples[std::size_t(v) * W + u];
      Vector3f rgb = s.rgb;
      const bool edge = (u > 0 && samples[std::size_t(v) * W + u - 1].key != s.key) ||
                        (u + 1 < W && samples[std::size_t(v) * W + u + 1].key != s.key) ||
                        (v > 0 && samples[std::size_t(v - 1) * W + u].key != s.key) ||
                        (v + 1 < H && samples[std::size_t(v + 1) * W + u].key != s.key);
      if (edge && options.antialias) {
        rgb.setZero();
        for (double du : {-0.25, 0.25})
          for (double dv : {-0.25, 0.25})
            rgb += shade(origin, R * direction(u + du, v + dv).normalized(), light).rgb;
        rgb *= 0.25f;
      }
      for (int c = 0; c < 3; ++c) {
        float value = rgb[c] * 255.0f;
        if (options.noise) value += float(options.noise_sigma) * fastNormal(noise);
        out[u][2 - c] = static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  });
}

Renderer::Renderer(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Scene& Renderer::scene() const { return impl_->scene; }

StereoFrame Renderer::render(const StereoCamera& camera, const Pose& left_to_world,
                             const RenderOptions& options, Rng& rng) {
  std::vector<Vector3d> wind;
  if (options.wind)
    wind = options.wind_model.sample(rng, static_cast<int>(impl_->scene.clusters.size()));
  return render(camera, left_to_world, options, wind, rng);
}

StereoFrame Renderer::render(const StereoCamera& camera, const Pose& left_to_world,
                             const RenderOptions& options, const std::vector<Vector3d>& wind,
                             Rng& rng) {
  impl_->embree.setWind(wind);
  const std::uint64_t noise_seed = options.noise ? rng.next() : 0;
  int threads = options.threads > 0 ? options.threads
                                    : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);
  // One flash midway between the lenses lights both images.
  const Vector3d light = left_to_world * Vector3d(0.5 * camera.baseline(), 0, 0);
  Pose right = left_to_world;
  right.translation() = left_to_world * Vector3d(camera.baseline(), 0, 0);
  StereoFrame frame;
  impl_->renderImage(camera, left_to_world, light, options, threads, noise_seed, 0, frame.left,
                     options.truth ? &frame : nullptr);
  impl_->renderImage(camera, right, light, options, threads, noise_seed, 1, frame.right, nullptr);
  frame.wind = impl_->embree.wind();
  return frame;
}

StereoFrame renderStereo(const Scene& scene, const StereoCamera& camera, const Pose& left_to_world,
                         const RenderOptions& options, Rng& rng) {
  Renderer renderer(scene);
  return renderer.render(camera, left_to_world, options, rng);
}

}  // namespace fvp::sim
