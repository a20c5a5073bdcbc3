#pragma once
// The Attention Region: the sphere around the target cluster that bounds the
// fine map, the sampling tree and the attention information gain.

#include <Eigen/Core>
#include <fvp/core/pose.hpp>
#include <optional>

namespace fvp {

/// Limits of an Attention Region (docs/input-limits.md): a fruitlet cluster
/// is ~0.06 m across and within reach of the robot.
constexpr double kMaxAttentionRadius = 10.0;      // metres
constexpr double kMaxAttentionDistance = 1000.0;  // metres, |centre| per axis

struct AttentionRegion {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.06;
  std::optional<Pose> tag_pose;  // tag centre to world, when a tag found it

  bool contains(const Eigen::Vector3d& p) const {
    return (p - center).squaredNorm() <= radius * radius;
  }
};

}  // namespace fvp
