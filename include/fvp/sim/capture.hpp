#pragma once
// Rendering a scene at a list of camera poses into a capture folder
// (docs/design.md#capture-folder), with optional exact truth and a preview.
//
// Capture folder contents written:
//   camera_info/{left,right}.yaml, images/{left,right}/NNNNNN.png, poses/NNNNNN.yaml,
//   ground_truth.yaml (target cluster + tag)
// with CaptureOptions::truth also:
//   truth/depth/NNNNNN.tiff      32-bit float z depth of the left image, metres, 0 = no hit
//   truth/disparity/NNNNNN.tiff  32-bit float fx*b/z, pixels, 0 = no hit
//   truth/instances/NNNNNN.png   16-bit instance ids, 0 = background, k = fruitlet id k-1
//   truth/instances.yaml         legend: instances: [{instance, fruitlet, cluster, color,
//                                diameter_mm, target}]
//   truth/wind.yaml              frames: [{frame, offsets: [[dx,dy,dz] per cluster]}] (metres)
// with CaptureOptions::preview also:
//   preview/NNNNNN.png           left image with ground-truth fruitlet outlines

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace fvp::sim {

struct CaptureOptions {
  RenderOptions render;  // render.truth is set from `truth`
  bool truth = false;
  bool preview = false;
  /// Wind and noise: frame k draws from Rng(seed).fork(k), so a frame looks
  /// the same whatever is rendered before it.
  std::uint64_t seed = 0;
  int first_frame = 0;
  // Frames before first_frame in the folder stay (a capture grows frame by
  // frame). A folder that already holds first_frame or later is an error,
  // unless `overwrite`: then its images, poses, disparities, masks, truth and
  // preview are removed first.
  bool overwrite = false;
};

/// The wind and noise seed of fvp-run --seed `session_seed`'s frames: with
/// it, fvp-sim-capture renders frame k exactly as that session's frame k.
inline std::uint64_t sessionCaptureSeed(std::uint64_t session_seed) {
  return Rng(session_seed).fork(1).next();
}

/// Renders every pose; calls `progress(i, n)` after each frame when given.
void writeSimCapture(const Scene& scene, const StereoCamera& camera, const std::vector<Pose>& poses,
                     const std::filesystem::path& folder, const CaptureOptions& options,
                     const std::function<void(int, int)>& progress = {});

/// The left image with each fruitlet's ground-truth silhouette outlined in its
/// palette colour (target cluster thicker, with ids) and the tag's outline,
/// fruitlets displaced by `wind` (per cluster; may be empty).
cv::Mat drawPreview(const cv::Mat& left, const Scene& scene, const StereoCamera& camera,
                    const Pose& left_to_world, const std::vector<Eigen::Vector3d>& wind);

}  // namespace fvp::sim
