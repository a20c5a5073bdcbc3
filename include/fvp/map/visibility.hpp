#pragma once
// How much of a fruitlet a camera would see (docs/design.md#whole-view-planner):
// the visibility likelihood of Isler et al. 2016 and Delmerico et al. 2018,
// the product of (1 - P_occ) over the voxels a ray crosses, on rays from the
// camera to points of the fruitlet's estimated sphere.
//
// The points cover the sphere's silhouette evenly (a sunflower pattern on
// the disc facing the camera, lifted onto the near surface), so the mean
// visibility is the share of the silhouette the camera would see: the
// quantity a mask's fill measures. A sample that projects outside the image
// counts as hidden. Each ray stops where it enters the sphere grown by
// `exclusion_margin`, so the fruitlet's own voxels never occlude it.
//
// P_occ is taken from the voxel's class: free 0, occupied 1 (the ray ends),
// unknown 1 - exp(-s / unknown_free_path) for a voxel of edge s. Both papers
// give an unknown voxel the uninformed 0.5, but then visibility depends on
// the map's resolution: ten 3 mm unknown voxels (3 cm of canopy not yet
// seen) would hide a fruitlet 1000 to 1, so every view through space not yet
// observed would look useless. A free path per metre of unknown space (the
// canopy's mean free path) makes it resolution-free.
//
// That path is the canopy's, and the canopy has a depth: the unknown space
// farther in front of a fruitlet is mostly the open alley the arm moves in,
// never seen only because no camera has looked through it yet. With
// `unknown_depth` set, unknown voxels occlude only within that distance of
// the ray's end at the fruitlet; without it, a view whose rays cross 15 cm
// of space not yet seen (any view off the first one's frustum) predicts
// about exp(-5) of a fruitlet, and the whole-view gain is blind to all but
// the views already taken.
//
// Templates on the map so that a caller can walk any map with DualMap's
// walkRay interface.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/sphere_interval.hpp>
#include <fvp/map/voxel_state.hpp>

namespace fvp {

struct VisibilityOptions {
  /// Mean free path of a ray through unknown space, metres: an unknown
  /// voxel of edge s lets a ray through with probability exp(-s / path).
  double unknown_free_path = 0.03;
  /// Metres in front of the fruitlet within which unknown space occludes
  /// (the canopy's depth); 0: unknown space occludes all along the ray.
  double unknown_depth = 0;
  int surface_samples = 24;  // points on the silhouette disc
  /// Added to the fruitlet's radius for the sphere whose voxels do not
  /// occlude: its estimated centre and radius are off by a few millimetres.
  double exclusion_margin = 0.004;
  double max_range = 0.6;  // farther surface points are not seen (the map's range)

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void VisibilityOptions::validate() const {
  requireOption("VisibilityOptions", "unknown_free_path", unknown_free_path, Range::positive(1e9));
  requireOption("VisibilityOptions", "unknown_depth", unknown_depth, Range::nonNegative(100));
  requireOption("VisibilityOptions", "surface_samples", surface_samples, Range::closed(1, 4096));
  requireOption("VisibilityOptions", "exclusion_margin", exclusion_margin, Range::nonNegative(1));
  requireOption("VisibilityOptions", "max_range", max_range, Range::positive(100));
}

/// A fruitlet as the planner knows it: centre and radius, metres.
struct FruitletSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

/// Visibility likelihood of the segment origin -> origin + length * direction
/// (unit): the product of (1 - P_occ) over the voxels it enters, 0 once it
/// meets an occupied one. Unknown voxels count only where the segment is
/// within `unknown_depth` of its end (0: everywhere). `Map` walks rays as
/// DualMap::walkRay does and has its config() resolutions.
template <class Map>
double rayVisibility(const Map& map, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction, double length, double unknown_free_path,
                     double unknown_depth = 0) {
  const double fine = map.config().fine_resolution, coarse = map.config().coarse_resolution;
  const double pass_fine = std::exp(-fine / unknown_free_path);
  const double pass_coarse = std::exp(-coarse / unknown_free_path);
  const double unknown_from = unknown_depth > 0 ? length - unknown_depth : 0;
  double visible = 1.0;
  map.walkRay(origin, direction, length, [&](const auto& voxel) {
    switch (voxel.state()) {
      case VoxelState::Occupied:
        visible = 0;
        return false;
      case VoxelState::Unknown: {
        const bool in_canopy = voxel.t_enter + (voxel.fine ? fine : coarse) > unknown_from;
        if (in_canopy) visible *= voxel.fine ? pass_fine : pass_coarse;
        return true;
      }
      default:
        return true;
    }
  });
  return visible;
}

/// The k-th of n points of the unit disc in a sunflower pattern (even area
/// coverage, no two samples on one radius).
inline Eigen::Vector2d sunflowerPoint(int k, int n) {
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  const double r = std::sqrt((k + 0.5) / n);
  return {r * std::cos(k * golden_angle), r * std::sin(k * golden_angle)};
}

/// Predicted visible share (0..1) of `fruitlet`'s silhouette from camera
/// pose `pose` (camera to world, optical frame) in `map`.
template <class Map>
double visibleFraction(const Map& map, const StereoCamera& camera, const Pose& pose,
                       const FruitletSphere& fruitlet, const VisibilityOptions& options = {}) {
  options.validate();
  const Eigen::Vector3d eye = pose.translation();
  const Eigen::Vector3d to_centre = fruitlet.centre - eye;
  const double distance = to_centre.norm();
  const int n = options.surface_samples;
  if (n < 1 || !(distance > fruitlet.radius + options.exclusion_margin)) return 0;
  const Eigen::Vector3d d = to_centre / distance;
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  const double keep_out = fruitlet.radius + options.exclusion_margin;
  const Pose world_to_camera = pose.inverse();
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = sunflowerPoint(k, n);
    const double height = std::sqrt(std::max(0.0, 1.0 - p.squaredNorm()));
    const Eigen::Vector3d surface =
        fruitlet.centre + fruitlet.radius * (p.x() * u + p.y() * v - height * d);
    const Eigen::Vector3d in_camera = world_to_camera * surface;
    if (!(in_camera.z() > 0)) continue;
    const Eigen::Vector2d pixel = camera.project(in_camera);
    if (pixel.x() < -0.5 || pixel.y() < -0.5 || pixel.x() > camera.width() - 0.5 ||
        pixel.y() > camera.height() - 0.5)
      continue;
    const Eigen::Vector3d ray = surface - eye;
    const double length = ray.norm();
    if (length > options.max_range) continue;
    const Eigen::Vector3d direction = ray / length;
    const auto inside = detail::lineSphereInterval(eye, direction, fruitlet.centre, keep_out);
    const double stop = inside ? std::min(length, inside->first) : length;
    if (stop > 0)
      sum += rayVisibility(map, eye, direction, stop, options.unknown_free_path,
                           options.unknown_depth);
    else
      sum += 1;  // the camera is at the fruitlet: nothing between
  }
  return sum / n;
}

}  // namespace fvp
