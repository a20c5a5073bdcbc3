#pragma once
// Small random scans around an Attention Region, shared by the map tests.

#include <octomap/Pointcloud.h>

#include <Eigen/Core>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/labeled_cloud.hpp>
#include <fvp/core/rng.hpp>

namespace fvp::test {

inline octomap::point3d toOctomap(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
}

/// The points of a scan as OctoMap's point cloud (float), for insertPointCloud.
inline octomap::Pointcloud toOctomap(const LabeledCloud& cloud) {
  octomap::Pointcloud out;
  for (const Eigen::Vector3d& p : cloud.points) out.push_back(toOctomap(p));
  return out;
}

/// A scan from `origin`: rays toward random points near the sphere (some end
/// inside it, some just past its surface, some beyond `far` metres so that a
/// max range truncates them), a third of them labelled ROI.
inline LabeledCloud randomScan(const AttentionRegion& region, const Eigen::Vector3d& origin,
                               int points, Rng& rng, double far = 0.8) {
  LabeledCloud cloud;
  cloud.origin = origin;
  for (int i = 0; i < points; ++i) {
    const double kind = rng.uniform();
    Eigen::Vector3d p;
    if (kind < 0.4) {  // inside or near the sphere
      p = region.center + rng.unitVector() * region.radius * rng.uniform(0.0, 1.3);
    } else if (kind < 0.6) {  // on a shell around the boundary
      p = region.center + rng.unitVector() * region.radius * rng.uniform(0.95, 1.05);
    } else if (kind < 0.85) {  // behind the sphere, as seen from the origin
      const Eigen::Vector3d axis = (region.center - origin).normalized();
      p = region.center + axis * rng.uniform(0.0, 0.25) + rng.unitVector() * rng.uniform(0.0, 0.15);
    } else {  // far away: beyond the max range
      p = origin + rng.unitVector() * rng.uniform(0.5, far);
    }
    cloud.points.push_back(p);
    cloud.roi.push_back(rng.uniform() < 0.33 ? 1 : 0);
  }
  return cloud;
}

}  // namespace fvp::test
