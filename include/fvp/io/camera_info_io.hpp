#pragma once
// ROS camera_info YAML (camera_calibration_parsers layout).

#include <filesystem>
#include <fvp/core/stereo_camera.hpp>

namespace fvp {

CameraInfo readCameraInfo(const std::filesystem::path& file);
void writeCameraInfo(const std::filesystem::path& file, const CameraInfo& info);

}  // namespace fvp
