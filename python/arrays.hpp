#pragma once
// NumPy <-> OpenCV / Eigen conversions of the bindings. Images leave C++
// without a copy: the array points into the cv::Mat's buffer and owns the Mat.
// Arrays entering C++ are wrapped, not copied, when they are C-contiguous of
// the right dtype (NumPy casts and copies them otherwise).

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <fvp/core/pose.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace fvp::python {

namespace py = pybind11;

/// The NumPy dtype of an OpenCV depth (CV_8U, CV_16U, CV_32F, ...).
inline py::dtype dtypeOf(int depth) {
  switch (depth) {
    case CV_8U:
      return py::dtype::of<std::uint8_t>();
    case CV_16U:
      return py::dtype::of<std::uint16_t>();
    case CV_32F:
      return py::dtype::of<float>();
    case CV_64F:
      return py::dtype::of<double>();
    default:
      throw std::invalid_argument("unsupported OpenCV depth " + std::to_string(depth));
  }
}

/// H x W (one channel) or H x W x C, sharing `mat`'s buffer. With `reverse_channels`
/// the channel axis runs backwards (a negative stride): BGR seen as RGB, no copy.
inline py::array toArray(cv::Mat mat, bool reverse_channels = false) {
  auto* owner = new cv::Mat(std::move(mat));
  py::capsule base(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  const auto row = static_cast<py::ssize_t>(owner->step[0]);
  const auto pixel = static_cast<py::ssize_t>(owner->elemSize());
  const auto value = static_cast<py::ssize_t>(owner->elemSize1());
  if (owner->channels() == 1)
    return py::array(dtypeOf(owner->depth()), {owner->rows, owner->cols}, {row, pixel}, owner->data,
                     base);
  std::uint8_t* first = owner->data;
  py::ssize_t channel = value;
  if (reverse_channels) {
    first += (owner->channels() - 1) * value;
    channel = -value;
  }
  return py::array(dtypeOf(owner->depth()), {owner->rows, owner->cols, owner->channels()},
                   {row, pixel, channel}, first, base);
}

/// A C-contiguous H x W array of T, cast from any numeric dtype.
template <typename T>
using Image = py::array_t<T, py::array::c_style | py::array::forcecast>;

/// A cv::Mat header over a 2-D image array (no copy; the array must outlive it).
template <typename T>
cv::Mat wrapImage(const Image<T>& image, const char* what) {
  if (image.ndim() != 2)
    throw py::value_error(std::string(what) + " must be a 2-D array, not " +
                          std::to_string(image.ndim()) + "-D");
  return cv::Mat(static_cast<int>(image.shape(0)), static_cast<int>(image.shape(1)),
                 cv::DataType<T>::type, const_cast<T*>(image.data()));
}

/// An 8-bit BGR cv::Mat (a copy) of an H x W x 3 RGB array.
cv::Mat bgrFromRgb(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb,
                   const char* what);

/// The pose of a 4x4 homogeneous matrix; ValueError unless its top-left 3x3
/// is a rotation and its last row is 0 0 0 1.
Pose poseFromMatrix(const Eigen::Matrix4d& matrix);

/// An N x 3 array of float64 as points.
std::vector<Eigen::Vector3d> pointsFromArray(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& points, const char* what);

}  // namespace fvp::python
