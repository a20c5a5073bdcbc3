// StereoCamera and CaptureFolder: a capture folder's frames as NumPy arrays.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fvp/core/stereo_camera.hpp>
#include <fvp/io/capture_folder.hpp>

#include "arrays.hpp"
#include "bindings.hpp"

namespace fvp::python {

namespace {

void bindCamera(py::module_& m) {
  py::class_<StereoCamera>(
      m, "StereoCamera",
      "Rectified pinhole stereo camera: the left camera's intrinsics (pixels,\n"
      "(0, 0) at the centre of the top-left pixel) and the baseline (metres).")
      .def(py::init<double, double, double, double, int, int, double>(), py::arg("fx"),
           py::arg("fy"), py::arg("cx"), py::arg("cy"), py::arg("width"), py::arg("height"),
           py::arg("baseline"))
      .def_static("field_default", &StereoCamera::fieldDefault,
                  "The simulated field camera: 1440x1080, fx = fy = 1740 px, baseline 0.06 m.")
      .def("scaled", &StereoCamera::scaled, py::arg("scale"),
           "The same camera with images scaled by `scale` (baseline unchanged).")
      .def_property_readonly("fx", &StereoCamera::fx)
      .def_property_readonly("fy", &StereoCamera::fy)
      .def_property_readonly("cx", &StereoCamera::cx)
      .def_property_readonly("cy", &StereoCamera::cy)
      .def_property_readonly("width", &StereoCamera::width)
      .def_property_readonly("height", &StereoCamera::height)
      .def_property_readonly("baseline", &StereoCamera::baseline)
      .def("project", &StereoCamera::project, py::arg("point"),
           "Pixel (u, v) of a point in the left optical frame (x right, y down, z forward).")
      .def("unproject", &StereoCamera::unproject, py::arg("u"), py::arg("v"), py::arg("depth"),
           "The point at depth z (metres) behind pixel (u, v), left optical frame.")
      .def("depth_from_disparity", &StereoCamera::depthFromDisparity, py::arg("disparity"))
      .def("disparity_from_depth", &StereoCamera::disparityFromDepth, py::arg("depth"))
      .def("__repr__", [](const StereoCamera& c) {
        return "StereoCamera(fx=" + std::to_string(c.fx()) + ", fy=" + std::to_string(c.fy()) +
               ", cx=" + std::to_string(c.cx()) + ", cy=" + std::to_string(c.cy()) +
               ", width=" + std::to_string(c.width()) + ", height=" + std::to_string(c.height()) +
               ", baseline=" + std::to_string(c.baseline()) + ")";
      });
}

// The reads release the GIL while the file is decoded.
template <cv::Mat (CaptureFolder::*read)(FrameId) const>
py::array readFrame(const CaptureFolder& capture, FrameId id, bool rgb) {
  cv::Mat mat;
  {
    py::gil_scoped_release release;
    mat = (capture.*read)(id);
  }
  return toArray(std::move(mat), rgb);
}

void bindCaptureFolder(py::module_& m) {
  py::class_<CaptureFolder>(
      m, "CaptureFolder",
      "A capture folder (camera_info/, images/left/, images/right/, disparities/, masks/,\n"
      "poses/): frames are listed from the file names and each part is read when asked for.")
      .def(py::init(&CaptureFolder::open), py::arg("path"),
           "Opens an existing capture folder; fvp.Error if `path` is not a folder.")
      .def_static("create", &CaptureFolder::create, py::arg("path"), py::arg("camera"),
                  "A new (or existing) capture folder with camera_info written for `camera`.")
      .def_property_readonly("root", &CaptureFolder::root)
      .def_property_readonly(
          "frame_ids", [](const CaptureFolder& c) { return c.frames(); },
          "Ids of the frames present in any stream, ascending.")
      .def_property_readonly("camera", &CaptureFolder::camera,
                             "The StereoCamera of camera_info/{left,right}.yaml.")
      .def(
          "pose", [](const CaptureFolder& c, FrameId id) { return c.pose(id).matrix(); },
          py::arg("id"), "Camera-to-world pose of frame `id` (left optical frame), 4x4 float64.")
      .def(
          "left_image",
          [](const CaptureFolder& c, FrameId id) {
            return readFrame<&CaptureFolder::leftImage>(c, id, true);
          },
          py::arg("id"),
          "Left image, uint8 H x W x 3 RGB: a view on the decoded BGR buffer with a negative\n"
          "channel stride (no copy; np.ascontiguousarray() for libraries that need one).")
      .def(
          "right_image",
          [](const CaptureFolder& c, FrameId id) {
            return readFrame<&CaptureFolder::rightImage>(c, id, true);
          },
          py::arg("id"), "Right image, uint8 H x W x 3 RGB (as left_image).")
      .def(
          "disparity",
          [](const CaptureFolder& c, FrameId id) {
            return readFrame<&CaptureFolder::disparity>(c, id, false);
          },
          py::arg("id"), "Disparity of the left image, float32 H x W, pixels, 0 = invalid.")
      .def(
          "mask",
          [](const CaptureFolder& c, FrameId id) {
            return readFrame<&CaptureFolder::mask>(c, id, false);
          },
          py::arg("id"), "Instance mask, uint16 H x W: detection label, 0 = background.")
      .def(
          "write_pose",
          [](const CaptureFolder& c, FrameId id, const Eigen::Matrix4d& pose) {
            c.writePose(id, poseFromMatrix(pose));
          },
          py::arg("id"), py::arg("pose"),
          "Writes poses/NNNNNN.yaml from a 4x4 camera-to-world pose.")
      .def(
          "write_left_image",
          [](const CaptureFolder& c, FrameId id, const Image<std::uint8_t>& rgb) {
            c.writeLeftImage(id, bgrFromRgb(rgb, "left image"));
          },
          py::arg("id"), py::arg("rgb"), "Writes images/left/NNNNNN.png from uint8 H x W x 3 RGB.")
      .def(
          "write_right_image",
          [](const CaptureFolder& c, FrameId id, const Image<std::uint8_t>& rgb) {
            c.writeRightImage(id, bgrFromRgb(rgb, "right image"));
          },
          py::arg("id"), py::arg("rgb"), "Writes images/right/NNNNNN.png from uint8 H x W x 3 RGB.")
      .def(
          "write_disparity",
          [](const CaptureFolder& c, FrameId id, const Image<float>& disparity) {
            c.writeDisparity(id, wrapImage(disparity, "disparity"));
          },
          py::arg("id"), py::arg("disparity"),
          "Writes disparities/NNNNNN.tiff (float32 pixels, 0 = invalid).")
      .def(
          "write_mask",
          [](const CaptureFolder& c, FrameId id, const Image<std::uint16_t>& mask) {
            c.writeMask(id, wrapImage(mask, "mask"));
          },
          py::arg("id"), py::arg("mask"),
          "Writes masks/NNNNNN.png (16-bit labels, 0 = background).")
      .def(
          "validate", [](const CaptureFolder& c) { c.validate(); },
          "Checks the folder (every stream complete, sizes equal camera_info's); fvp.Error\n"
          "naming the first offending file.")
      .def("__repr__",
           [](const CaptureFolder& c) { return "CaptureFolder('" + c.root().string() + "')"; });
}

}  // namespace

void bindCapture(py::module_& m) {
  bindCamera(m);
  bindCaptureFolder(m);
}

}  // namespace fvp::python
