#pragma once
// The Attention Region: the sphere around the target cluster that bounds the
// fine map, the sampling tree and the attention information gain.

#include <Eigen/Core>
#include <fvp/core/pose.hpp>
#include <optional>

namespace fvp {

struct AttentionRegion {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.06;
  std::optional<Pose> tag_pose;  // tag centre to world, when a tag found it

  bool contains(const Eigen::Vector3d& p) const {
    return (p - center).squaredNorm() <= radius * radius;
  }
};

}  // namespace fvp
