#include <algorithm>
#include <atomic>
#include <fvp/core/error.hpp>
#include <fvp/map/information_gain.hpp>
#include <thread>

namespace fvp {

std::vector<Eigen::Vector3d> cameraRayGrid(const StereoCamera& camera, const GainConfig& config) {
  if (config.rays_x < 1 || config.rays_y < 1)
    throw Error("information gain: ray grid must be >= 1x1");
  if (camera.width() <= 0 || camera.height() <= 0)
    throw Error("information gain: camera has no image size");
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(static_cast<std::size_t>(config.rays_x) * config.rays_y);
  for (int j = 0; j < config.rays_y; ++j) {
    const double v = (j + 0.5) * camera.height() / config.rays_y - 0.5;
    for (int i = 0; i < config.rays_x; ++i) {
      const double u = (i + 0.5) * camera.width() / config.rays_x - 0.5;
      rays.push_back(camera.ray(u, v));
    }
  }
  return rays;
}

namespace {

struct RayCounts {
  std::size_t voxels = 0, unknown = 0, attention = 0, unknown_attention = 0;
};

RayCounts castGainRay(const DualMap& map, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, double max_range) {
  RayCounts counts;
  map.walkRay(origin, direction, max_range, [&](const RayStep& voxel) {
    const VoxelState state = voxel.state();
    const bool unknown = state == VoxelState::Unknown;
    const bool in_attention = voxel.inAttention();
    ++counts.voxels;
    counts.unknown += unknown;
    counts.attention += in_attention;
    counts.unknown_attention += unknown && in_attention;
    return state != VoxelState::Occupied;  // the occupied voxel counts, then the ray ends
  });
  return counts;
}

ViewpointGain gainOfRays(const DualMap& map, const std::vector<Eigen::Vector3d>& camera_rays,
                         const Pose& pose, double max_range) {
  ViewpointGain gain;
  const Eigen::Vector3d origin = pose.translation();
  double attention_sum = 0, unknown_sum = 0;
  for (const Eigen::Vector3d& ray : camera_rays) {
    const RayCounts c = castGainRay(map, origin, pose.linear() * ray, max_range);
    if (c.attention > 0) attention_sum += static_cast<double>(c.unknown_attention) / c.attention;
    if (c.voxels > 0) unknown_sum += static_cast<double>(c.unknown) / c.voxels;
    gain.voxels += c.voxels;
    gain.unknown_voxels += c.unknown;
    gain.attention_voxels += c.attention;
    gain.unknown_attention_voxels += c.unknown_attention;
  }
  gain.rays = camera_rays.size();
  if (gain.rays > 0) {
    gain.attention = attention_sum / static_cast<double>(gain.rays);
    gain.unknown = unknown_sum / static_cast<double>(gain.rays);
  }
  return gain;
}

}  // namespace

ViewpointGain evaluateViewpoint(const DualMap& map, const StereoCamera& camera, const Pose& pose,
                                const GainConfig& config) {
  return gainOfRays(map, cameraRayGrid(camera, config), pose, config.max_range);
}

std::vector<ViewpointGain> evaluateViewpoints(const DualMap& map, const StereoCamera& camera,
                                              const std::vector<Pose>& poses,
                                              const GainConfig& config, unsigned threads) {
  const std::vector<Eigen::Vector3d> rays = cameraRayGrid(camera, config);
  std::vector<ViewpointGain> gains(poses.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, poses.size()));
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < poses.size(); i = next++) {
      gains[i] = gainOfRays(map, rays, poses[i], config.max_range);
    }
  };
  if (threads <= 1) {
    work();
    return gains;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  return gains;
}

}  // namespace fvp
