#pragma once
// Rigid poses. A pose is an Eigen::Isometry3d; in fvp it maps a frame's
// coordinates into the world frame (camera-to-world for camera poses).

#include <Eigen/Geometry>
#include <string>

namespace fvp {

using Pose = Eigen::Isometry3d;

/// A pose from a translation and a quaternion {w, x, y, z}. A non-unit
/// quaternion is normalised; one with a NaN/inf component or (near) zero norm
/// throws fvp::Error naming `what` (e.g. the file it came from).
Pose makePose(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation,
              const std::string& what = "pose");

/// A camera pose at `eye` whose optical axis (+z) points at `target`, with the
/// image's "up" (-y) as close as possible to world `up`.
Pose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
            const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// Angle of the relative rotation between two poses, radians.
double rotationDistance(const Pose& a, const Pose& b);

}  // namespace fvp
