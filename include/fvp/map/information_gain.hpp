#pragma once
// Viewpoint information gain (docs/design.md#information-gain): a grid
// of rays over the camera's field of view is cast through the map from the
// camera centre, each stopping at the first occupied voxel (which is counted)
// or at max_range.
//
//   attention IG (FVP):  IG_r = N(unknown and in attention) / N(in attention),
//                        0 when the ray meets no voxel in attention; IG = mean over rays.
//   unknown IG (NAG-FVP, RVP): IG_r = N(unknown) / N(all voxels on the ray);
//                        IG = mean over rays. A voxel counts once per ray whatever its
//                        size, so the figure is a fraction in [0, 1] like the attention IG
//                        and takes the same utility weights. Raw counts are kept too.

#include <Eigen/Core>
#include <cstddef>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/dual_map.hpp>
#include <vector>

namespace fvp {

struct GainConfig {
  int rays_x = 32;         // rays across the image width
  int rays_y = 24;         // rays across the image height
  double max_range = 0.6;  // ray length, metres
};

struct ViewpointGain {
  double attention = 0;  // attention IG (FVP)
  double unknown = 0;    // unknown-voxel IG (NAG-FVP, RVP)
  std::size_t rays = 0;
  std::size_t voxels = 0;                    // voxels traversed, all rays
  std::size_t unknown_voxels = 0;            // of which unknown
  std::size_t attention_voxels = 0;          // of which in attention
  std::size_t unknown_attention_voxels = 0;  // of which unknown and in attention
};

/// Unit ray directions in the camera (optical) frame: pixel centres of a
/// rays_x by rays_y grid, u_i = (i + 0.5) * width / rays_x - 0.5 (v alike).
std::vector<Eigen::Vector3d> cameraRayGrid(const StereoCamera& camera, const GainConfig& config);

/// The gain of one camera pose (camera-to-world, optical frame). A candidate
/// looking at a target is `lookAt(eye, target)`.
ViewpointGain evaluateViewpoint(const DualMap& map, const StereoCamera& camera, const Pose& pose,
                                const GainConfig& config = {});

/// The gains of many poses, in order, on `threads` threads (0 = all cores).
/// The map is only read.
std::vector<ViewpointGain> evaluateViewpoints(const DualMap& map, const StereoCamera& camera,
                                              const std::vector<Pose>& poses,
                                              const GainConfig& config = {}, unsigned threads = 0);

}  // namespace fvp
