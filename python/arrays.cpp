#include "arrays.hpp"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace fvp::python {

cv::Mat bgrFromRgb(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb,
                   const char* what) {
  if (rgb.ndim() != 3 || rgb.shape(2) != 3)
    throw py::value_error(std::string(what) + " must be an H x W x 3 RGB array");
  const cv::Mat view(static_cast<int>(rgb.shape(0)), static_cast<int>(rgb.shape(1)), CV_8UC3,
                     const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

Pose poseFromMatrix(const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix3d rotation = matrix.topLeftCorner<3, 3>();
  const bool rigid =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <
          1e-6 &&
      rotation.determinant() > 0 &&
      (matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() < 1e-12;
  if (!rigid)
    throw py::value_error("a pose must be a 4x4 rigid transform (rotation, translation, 0 0 0 1)");
  Pose pose = Pose::Identity();
  pose.linear() = rotation;
  pose.translation() = matrix.topRightCorner<3, 1>();
  return pose;
}

std::vector<Eigen::Vector3d> pointsFromArray(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
    const char* what) {
  if (points.ndim() != 2 || points.shape(1) != 3)
    throw py::value_error(std::string(what) + " must be an N x 3 array");
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(points.shape(0)));
  const auto p = points.unchecked<2>();
  for (py::ssize_t i = 0; i < points.shape(0); ++i) out[i] = {p(i, 0), p(i, 1), p(i, 2)};
  return out;
}

}  // namespace fvp::python
