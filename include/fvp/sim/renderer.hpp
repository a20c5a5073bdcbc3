#pragma once
// Embree ray-cast stereo rendering of a scene: rectified left and right images
// lit by ONE flash midway between the lenses (identical shading in both views,
// as the real camera's single flash), plus exact per-pixel truth for the left
// image.

#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/sim/scene.hpp>
#include <fvp/sim/wind.hpp>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace fvp::sim {

struct RenderOptions {
  bool wind = true;          // displace each cluster rigidly (WindModel)
  bool noise = true;         // Gaussian sensor noise on the 8-bit images
  double noise_sigma = 2.0;  // grey levels
  bool antialias = true;     // 2x2 supersampling of pixels on object edges
  bool truth = true;         // fill depth/disparity/instances of StereoFrame
  int threads = 0;           // 0 = std::thread::hardware_concurrency()
  // Only these pixels are rendered (in both images; the rest black, truth 0);
  // empty = the whole image. Inside the window the pixels equal those of the
  // full image (except antialiasing on its border). For the closed loop: SGBM
  // on a crop needs only the crop plus its disparity range to the left.
  cv::Rect window;
  WindModel wind_model;
};

struct StereoFrame {
  cv::Mat left, right;  // CV_8UC3 BGR
  // Left-image truth at pixel centres (no antialiasing), when options.truth:
  cv::Mat depth;      // CV_32FC1, z in the left optical frame, metres; 0 = nothing hit
  cv::Mat disparity;  // CV_32FC1, fx*baseline/depth, pixels; 0 = nothing hit
  cv::Mat instances;  // CV_16UC1, fruitlet id + 1; 0 = not a fruitlet
  std::vector<Eigen::Vector3d> wind;  // this frame's offset of each cluster, world, metres
};

/// Holds the Embree scene of one fvp scene: build once, render many frames.
/// Not copyable; one render at a time per Renderer (it uses all threads).
class Renderer {
 public:
  explicit Renderer(const Scene& scene);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// One stereo pair with the left camera at `left_to_world` (optical frame).
  /// Wind offsets, then noise, are drawn from `rng`.
  StereoFrame render(const StereoCamera& camera, const Pose& left_to_world,
                     const RenderOptions& options, Rng& rng);
  /// Same, with given per-cluster offsets (size = clusters; empty = none).
  StereoFrame render(const StereoCamera& camera, const Pose& left_to_world,
                     const RenderOptions& options, const std::vector<Eigen::Vector3d>& wind,
                     Rng& rng);

  /// Same as the first, into `frame`, reusing its buffers when they have the
  /// right size and nobody else shares them (saves page faults on every frame
  /// in a closed loop that keeps one StereoFrame).
  void render(const StereoCamera& camera, const Pose& left_to_world, const RenderOptions& options,
              Rng& rng, StereoFrame& frame);

  const Scene& scene() const;

 private:
  void renderInto(const StereoCamera& camera, const Pose& left_to_world,
                  const RenderOptions& options, const std::vector<Eigen::Vector3d>& wind, Rng& rng,
                  StereoFrame& frame);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: builds a Renderer and renders one frame.
StereoFrame renderStereo(const Scene& scene, const StereoCamera& camera, const Pose& left_to_world,
                         const RenderOptions& options, Rng& rng);

}  // namespace fvp::sim
