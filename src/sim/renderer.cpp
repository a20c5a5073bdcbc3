// Ray casting and shading of stereo pairs. One primary ray per pixel gives
// colour and the exact truth; pixels on an object (or tag cell) boundary are
// re-rendered with 2x2 supersampling; then sensor noise and 8-bit output.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sim/renderer.hpp>
#include <limits>
#include <thread>

#include "embree_scene.hpp"
#include "tag_pattern.hpp"
#include "texture.hpp"

namespace fvp::sim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

// Nearer than this the camera's exposure keeps surfaces at full brightness;
// beyond it the flash falls off steeply (inverse square, steepened by the
// short exposure), so the background past ~1 m is dark.
constexpr double kExposureDistance = 0.6;
// Fruitlet brightness texture and shading depth (see shadeHit), and the
// texture's feature size (0.8 mm: about 4 px at 0.35 m for SGBM's 3x3 blocks).
constexpr float kFruitletTexture = 0.09f;
constexpr double kFruitletShading = 0.05;
constexpr float kFruitletTextureScale = 0.0008f;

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
  if (distance <= kExposureDistance) return 1.0;
  const double r = kExposureDistance / distance;
  return (r * r) * (r * r);
}

// A small inline generator for per-pixel noise (seeded from fvp::Rng per
// row, so the noise is deterministic whatever the thread count).
struct PixelNoise {
  std::uint64_t state;
  void skip(std::uint64_t draws) { state += draws * 0x9e3779b97f4a7c15ULL; }
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

// Approximately standard normal from one 64-bit draw (Irwin-Hall of four
// 16-bit uniforms): cheap enough for every pixel channel.
float fastNormal(PixelNoise& rng) {
  const std::uint64_t x = rng.next();
  const float sum =
      float(x & 0xffff) + float((x >> 16) & 0xffff) + float((x >> 32) & 0xffff) + float(x >> 48);
  return (sum / 65535.0f - 2.0f) * 1.7320508f;
}

// (Re)allocates `m` unless it already has this shape and nobody else shares
// its pixels: fresh multi-megabyte buffers cost page faults on every frame.
void prepare(cv::Mat& m, int rows, int cols, int type, bool clear) {
  if (m.u && m.u->refcount > 1) m.release();
  m.create(rows, cols, type);
  if (clear) m.setTo(0);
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

// Lane k of an Embree ray packet (RTCRayHit4, RTCRayHit16): a ray from
// `origin` along `direction` with no hit yet.
template <typename Packet>
void initRay(Packet& rh, int k, const Vector3d& origin, const Vector3d& direction) {
  rh.ray.org_x[k] = float(origin.x());
  rh.ray.org_y[k] = float(origin.y());
  rh.ray.org_z[k] = float(origin.z());
  rh.ray.dir_x[k] = float(direction.x());
  rh.ray.dir_y[k] = float(direction.y());
  rh.ray.dir_z[k] = float(direction.z());
  rh.ray.tnear[k] = 0.0f;
  rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
  rh.ray.mask[k] = 0xffffffffu;
  rh.ray.flags[k] = 0;
  rh.ray.time[k] = 0;
  rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const Scene& s)
      : scene(s),
        embree(scene),
        tag(tagPattern(scene.tag.family, scene.tag.id)),
        world_to_tag(scene.tag.pose.inverse()) {}

  struct Hit {
    unsigned instance, geometry, primitive;
    float t;
    Vector3d normal;  // geometric, unnormalised
  };
  Sample shadeHit(const Hit& hit, const Vector3d& origin, const Vector3d& dir,
                  const Vector3d& light) const;
  /// Mean colour of four rays (a 2x2 sub-pixel grid) traced as one packet;
  /// `direction(k)` is the camera-frame direction of ray k.
  template <typename Direction>
  Vector3f supersample(const Vector3d& origin, const Eigen::Matrix3d& R, const Direction& direction,
                       const Vector3d& light) const;
  /// The primary rays of a 4x4 pixel tile as one coherent Embree packet.
  void traceTile(const StereoCamera& camera, const Pose& pose, const Vector3d& light,
                 const cv::Rect& window, int u0, int v0, Sample* samples) const;
  void renderImage(const StereoCamera& camera, const Pose& pose, const Vector3d& light,
                   const RenderOptions& options, int threads, std::uint64_t noise_seed, int side,
                   cv::Mat& image, StereoFrame* truth) const;

  Scene scene;
  EmbreeScene embree;
  mutable std::vector<Sample> buffer;  // reused between frames (no page faults)
  TagPattern tag;
  Pose world_to_tag;
};

Sample Renderer::Impl::shadeHit(const Hit& hit, const Vector3d& origin, const Vector3d& dir,
                                const Vector3d& light) const {
  Sample s;
  const unsigned instance = hit.instance;
  const GeometryInfo& info = embree.info(instance, hit.geometry);
  const int group = embree.group(instance);
  const Vector3d p = origin + double(hit.t) * dir;
  // Texture lives in the rest frame, so it moves with a cluster in the wind.
  const Vector3d rest = group == kStatic ? p : Vector3d(p - embree.wind()[group]);
  const Vector3f r = rest.cast<float>();
  const Vector3d n = hit.normal.normalized();
  const Vector3d to_light = light - p;
  const double distance = to_light.norm();
  const double cosine = std::abs(n.dot(to_light) / distance);
  double lambert = 0.1 + 0.9 * cosine;
  const float gain = float(falloff(distance));  // 1 within the exposure distance

  unsigned object = hit.primitive;
  unsigned sub = 0;
  Vector3f albedo = Vector3f::Zero();
  switch (info.kind) {
    case PartKind::Bark: {
      object = hit.primitive / kTrianglesPerSegment;
      // The smooth cone normal (the mesh is faceted); axis direction on the cap.
      const Segment& seg = scene.segments[info.objects[object]];
      const Vector3d axis = seg.b - seg.a;
      const Vector3d from_a = rest - seg.a;
      const Vector3d radial = from_a - from_a.dot(axis) / axis.squaredNorm() * axis;
      const bool cap = hit.primitive % kTrianglesPerSegment >= 2 * unsigned(kSegmentSides);
      const Vector3d smooth =
          cap || radial.squaredNorm() < 1e-16 ? axis.normalized() : radial.normalized();
      const double c = std::abs(smooth.dot(to_light) / distance);
      lambert = 0.1 + 0.9 * c;
      if (info.pedicel[object])
        albedo = Vector3f(0.24f, 0.40f, 0.12f) *
                 (0.8f + 0.4f * solidTexture(r.x(), r.y(), r.z(), 0.001f)) * float(lambert);
      else
        albedo = Vector3f(0.32f, 0.23f, 0.16f) *
                 (0.55f + 0.9f * solidTexture(r.x(), r.y(), r.z(), 0.002f)) * float(lambert);
      break;
    }
    case PartKind::Leaf: {
      object = hit.primitive / kTrianglesPerLeaf;
      const Leaf& leaf = scene.leaves[info.objects[object]];
      albedo = Vector3f(0.20f, 0.42f, 0.10f) * float(leaf.shade) *
               (0.7f + 0.6f * solidTexture(r.x(), r.y(), r.z(), 0.003f)) * float(lambert);
      break;
    }
    case PartKind::Fruitlet: {
      const Fruitlet& f = scene.fruitlets[info.objects[hit.primitive]];
      const auto& rgb = fruitletPalette()[f.color].rgb;
      // Segmentation assigns pixels to the nearest palette colour in HSV
      // within 0.15 (docs/design.md#segmentation). Every palette colour has V = 1, so
      // scaling the colour uniformly keeps hue and saturation exactly and
      // moves a pixel away from all palette colours alike: texture and
      // shading live in V only, within [~0.86, 1] inside the exposure distance.
      const float texture = std::clamp(
          2.0f * solidTexture(r.x(), r.y(), r.z(), kFruitletTextureScale) - 0.5f, 0.0f, 1.0f);
      const float v = float(1.0 - kFruitletShading * (1.0 - cosine)) *
                      (1.0f - kFruitletTexture * (1.0f - texture));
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
  s.key = mixKey(instance, hit.geometry, object, sub);
  s.depth = hit.t;  // ray parameter; converted to z by the caller
  return s;
}

template <typename Direction>
Vector3f Renderer::Impl::supersample(const Vector3d& origin, const Eigen::Matrix3d& R,
                                     const Direction& direction, const Vector3d& light) const {
  RTCRayHit4 rh;
  alignas(16) int valid[4] = {-1, -1, -1, -1};
  Vector3d dirs[4];
  for (int k = 0; k < 4; ++k) {
    dirs[k] = R * direction(k).normalized();
    initRay(rh, k, origin, dirs[k]);
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect4(valid, embree.top(), &context, &rh);
  Vector3f sum = Vector3f::Zero();
  for (int k = 0; k < 4; ++k)
    if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID)
      sum += shadeHit({rh.hit.instID[0][k], rh.hit.geomID[k], rh.hit.primID[k], rh.ray.tfar[k],
                       Vector3d(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k])},
                      origin, dirs[k], light)
                 .rgb;
  return 0.25f * sum;
}

void Renderer::Impl::traceTile(const StereoCamera& camera, const Pose& pose, const Vector3d& light,
                               const cv::Rect& window, int u0, int v0, Sample* samples) const {
  const int W = camera.width();
  const Eigen::Matrix3d R = pose.linear();
  const Vector3d origin = pose.translation();
  RTCRayHit16 rh;
  alignas(64) int valid[16];
  double norms[16];
  Vector3d dirs[16];
  for (int k = 0; k < 16; ++k) {
    const int u = u0 + (k & 3), v = v0 + (k >> 2);
    valid[k] = window.contains(cv::Point(u, v)) ? -1 : 0;
    const Vector3d d((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(), 1.0);
    norms[k] = d.norm();
    dirs[k] = R * (d / norms[k]);
    initRay(rh, k, origin, dirs[k]);
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, embree.top(), &context, &rh);
  for (int k = 0; k < 16; ++k) {
    if (!valid[k]) continue;
    const int u = u0 + (k & 3), v = v0 + (k >> 2);
    Sample s;
    if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
      s = shadeHit({rh.hit.instID[0][k], rh.hit.geomID[k], rh.hit.primID[k], rh.ray.tfar[k],
                    Vector3d(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k])},
                   origin, dirs[k], light);
      s.depth = float(double(s.depth) / norms[k]);  // ray length -> z
    }
    samples[std::size_t(v) * W + u] = s;
  }
}

void Renderer::Impl::renderImage(const StereoCamera& camera, const Pose& pose,
                                 const Vector3d& light, const RenderOptions& options, int threads,
                                 std::uint64_t noise_seed, int side, cv::Mat& image,
                                 StereoFrame* truth) const {
  const int W = camera.width(), H = camera.height();
  const Eigen::Matrix3d R = pose.linear();
  const Vector3d origin = pose.translation();
  auto direction = [&](double u, double v) {
    return Vector3d((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(), 1.0);
  };
  const cv::Rect r =
      options.window.empty() ? cv::Rect(0, 0, W, H) : options.window & cv::Rect(0, 0, W, H);
  const bool partial = r != cv::Rect(0, 0, W, H);
  std::vector<Sample>& samples = buffer;
  samples.resize(std::size_t(W) * H);
  const int tile_rows = (r.height + 3) / 4;
  parallelRows(tile_rows, threads, [&](int row) {
    for (int u0 = r.x; u0 < r.x + r.width; u0 += 4)
      traceTile(camera, pose, light, r, u0, r.y + 4 * row, samples.data());
  });
  if (truth) {
    prepare(truth->depth, H, W, CV_32FC1, partial);
    prepare(truth->disparity, H, W, CV_32FC1, partial);
    prepare(truth->instances, H, W, CV_16UC1, partial);
    const double fb = camera.fx() * camera.baseline();
    parallelRows(r.height, threads, [&](int row) {
      const int v = r.y + row;
      auto* depth = truth->depth.ptr<float>(v);
      auto* disparity = truth->disparity.ptr<float>(v);
      auto* instances = truth->instances.ptr<std::uint16_t>(v);
      for (int u = r.x; u < r.x + r.width; ++u) {
        const Sample& s = samples[std::size_t(v) * W + u];
        depth[u] = s.depth;
        disparity[u] = s.depth > 0 ? float(fb / s.depth) : 0.0f;
        instances[u] = static_cast<std::uint16_t>(s.fruitlet + 1);
      }
    });
  }
  prepare(image, H, W, CV_8UC3, partial);
  const Rng noise_base(noise_seed);
  const int right = r.x + r.width, bottom = r.y + r.height;
  parallelRows(r.height, threads, [&](int row) {
    const int v = r.y + row;
    // Noise is a function of the pixel (the generator jumps to column r.x),
    // so a window renders exactly the pixels of the full image.
    PixelNoise noise{noise_base.fork(std::uint64_t(side) * H + v).next()};
    noise.skip(3 * std::uint64_t(r.x));
    auto* out = image.ptr<cv::Vec3b>(v);
    for (int u = r.x; u < right; ++u) {
      const Sample& s = samples[std::size_t(v) * W + u];
      Vector3f rgb = s.rgb;
      const bool edge = (u > r.x && samples[std::size_t(v) * W + u - 1].key != s.key) ||
                        (u + 1 < right && samples[std::size_t(v) * W + u + 1].key != s.key) ||
                        (v > r.y && samples[std::size_t(v - 1) * W + u].key != s.key) ||
                        (v + 1 < bottom && samples[std::size_t(v + 1) * W + u].key != s.key);
      if (edge && options.antialias) {
        rgb = supersample(
            origin, R,
            [&](int k) {
              return direction(u + (k & 1 ? 0.25 : -0.25), v + (k & 2 ? 0.25 : -0.25));
            },
            light);
      }
      for (int c = 0; c < 3; ++c) {
        float value = rgb[c] * 255.0f;
        if (options.noise) value += float(options.noise_sigma) * fastNormal(noise);
        out[u][2 - c] = static_cast<unsigned char>(std::clamp(value, 0.0f, 255.0f) + 0.5f);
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
  StereoFrame frame;
  render(camera, left_to_world, options, rng, frame);
  return frame;
}

void Renderer::render(const StereoCamera& camera, const Pose& left_to_world,
                      const RenderOptions& options, Rng& rng, StereoFrame& frame) {
  std::vector<Vector3d> wind;
  if (options.wind)
    wind = options.wind_model.sample(rng, static_cast<int>(impl_->scene.clusters.size()));
  renderInto(camera, left_to_world, options, wind, rng, frame);
}

StereoFrame Renderer::render(const StereoCamera& camera, const Pose& left_to_world,
                             const RenderOptions& options, const std::vector<Vector3d>& wind,
                             Rng& rng) {
  StereoFrame frame;
  renderInto(camera, left_to_world, options, wind, rng, frame);
  return frame;
}

void Renderer::renderInto(const StereoCamera& camera, const Pose& left_to_world,
                          const RenderOptions& options, const std::vector<Vector3d>& wind, Rng& rng,
                          StereoFrame& frame) {
  impl_->embree.setWind(wind);
  const std::uint64_t noise_seed = options.noise ? rng.next() : 0;
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);
  // One flash midway between the lenses lights both images.
  const Vector3d light = left_to_world * Vector3d(0.5 * camera.baseline(), 0, 0);
  Pose right = left_to_world;
  right.translation() = left_to_world * Vector3d(camera.baseline(), 0, 0);
  if (!options.truth) frame.depth = frame.disparity = frame.instances = cv::Mat();
  impl_->renderImage(camera, left_to_world, light, options, threads, noise_seed, 0, frame.left,
                     options.truth ? &frame : nullptr);
  impl_->renderImage(camera, right, light, options, threads, noise_seed, 1, frame.right, nullptr);
  frame.wind = impl_->embree.wind();
}

StereoFrame renderStereo(const Scene& scene, const StereoCamera& camera, const Pose& left_to_world,
                         const RenderOptions& options, Rng& rng) {
  Renderer renderer(scene);
  return renderer.render(camera, left_to_world, options, rng);
}

}  // namespace fvp::sim
