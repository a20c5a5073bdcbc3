#pragma once
// Shared by the robot tests: the URDF under test and an independent model of
// the robot written straight from the UR5's DH table (docs/design.md#robot) and
// the URDF's documented mounting offsets, not from fvp's kinematics code.

#include <Eigen/Dense>
#include <cmath>
#include <fvp/robot/robot_model.hpp>
#include <string>

namespace fvp::test {

/// A number in scientific notation, for RecordProperty.
inline std::string sci(double value) {
  std::ostringstream out;
  out << std::scientific << value;
  return out.str();
}

inline std::string urdfPath() {
  return std::string(FVP_SOURCE_DIR) + "/data/robots/ur5_slider.urdf";
}

inline const RobotModel& robot() {
  static const RobotModel model = RobotModel::load(urdfPath());
  return model;
}

/// The classic DH matrix, written out element by element.
inline Eigen::Matrix4d dhMatrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return m;
}

/// UR5 arm base (DH frame 0) to flange (DH frame 6).
inline Eigen::Matrix4d ur5Dh(const Eigen::Matrix<double, 6, 1>& q) {
  const double pi = 3.14159265358979323846;
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) m = m * dhMatrix(q[i], d[i], a[i], alpha[i]);
  return m;
}

/// Slider base to camera left optical frame: rail top 0.08 m, carriage 0.03 m,
/// slider along x, then the arm, then the lens 0.06 m out and 0.03 m left.
inline Eigen::Matrix4d cameraInBase(const Eigen::Matrix<double, 7, 1>& q) {
  Eigen::Matrix4d slider = Eigen::Matrix4d::Identity();
  slider(0, 3) = q[0];
  slider(2, 3) = 0.08 + 0.03;
  Eigen::Matrix4d lens = Eigen::Matrix4d::Identity();
  lens(0, 3) = -0.03;
  lens(2, 3) = 0.06;
  return slider * ur5Dh(q.tail<6>()) * lens;
}

}  // namespace fvp::test
