#include <Eigen/Geometry>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/planning/fibonacci.hpp>

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;
// pi * (3 - sqrt(5)): consecutive spiral points turn by this much.
const double kGoldenAngle = kPi * (3.0 - std::sqrt(5.0));

Eigen::Vector3d onCap(const Eigen::Matrix3d& frame, double cos_polar, double azimuth) {
  const double sin_polar = std::sqrt(std::max(0.0, 1.0 - cos_polar * cos_polar));
  return frame *
         Eigen::Vector3d(sin_polar * std::cos(azimuth), sin_polar * std::sin(azimuth), cos_polar);
}

void checkCap(const Eigen::Vector3d& axis, double half_angle) {
  if (!(axis.norm() > 1e-12)) throw Error("cap axis is zero");
  if (!(half_angle > 0.0 && half_angle <= kPi)) throw Error("cap half-angle must be in (0, pi]");
}

}  // namespace

Eigen::Matrix3d frameAround(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d helper =
      std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

std::vector<Eigen::Vector3d> fibonacciCap(int count, const Eigen::Vector3d& axis, double half_angle,
                                          double phase) {
  checkCap(axis, half_angle);
  std::vector<Eigen::Vector3d> points;
  if (count <= 0) return points;
  const Eigen::Matrix3d frame = frameAround(axis);
  const double height = 1.0 - std::cos(half_angle);  // of the cap, on the unit sphere
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double cos_polar = 1.0 - height * (i + 0.5) / count;
    points.push_back(onCap(frame, cos_polar, i * kGoldenAngle + phase));
  }
  return points;
}

Eigen::Vector3d capDirection(const Eigen::Vector3d& axis, double half_angle, double u1, double u2) {
  checkCap(axis, half_angle);
  // Archimedes: height along the axis is uniform for a uniform area measure.
  const double cos_polar = 1.0 - (1.0 - std::cos(half_angle)) * u1;
  return onCap(frameAround(axis), cos_polar, 2.0 * kPi * u2);
}

}  // namespace fvp
