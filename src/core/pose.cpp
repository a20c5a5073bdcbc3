#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>

namespace fvp {

Pose makePose(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation,
              const std::string& what) {
  if (!translation.allFinite()) throw Error(what, "translation is not finite");
  if (!rotation.coeffs().allFinite()) throw Error(what, "quaternion is not finite");
  // Scale by the largest component first: the norm of components near 1e200
  // overflows to inf and would normalise to zero (read as the identity).
  const double largest = rotation.coeffs().cwiseAbs().maxCoeff();
  if (largest < 1e-9) throw Error(what, "quaternion has zero norm");
  Eigen::Quaterniond unit(rotation.coeffs() / largest);
  unit.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = unit.toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

Pose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  // Choose a helper "up" that is not parallel to the viewing direction.
  Eigen::Vector3d helper = up.normalized();
  if (std::abs(z.dot(helper)) > 0.999) helper = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = z.cross(helper).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                    // image down
  Pose pose = Pose::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

double rotationDistance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace fvp
