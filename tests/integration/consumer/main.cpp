// Writes and reads back a pose and a camera through the installed fvp::io.
#include <filesystem>
#include <fvp/io/camera_info_io.hpp>
#include <fvp/io/pose_io.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::filesystem::path dir = argv[1];
  const fvp::StereoCamera camera = fvp::StereoCamera::fieldDefault();
  fvp::writeCameraInfo(dir / "right.yaml", camera.rightInfo());
  const fvp::CameraInfo right = fvp::readCameraInfo(dir / "right.yaml");
  fvp::Pose pose = fvp::lookAt({0, -0.4, 1}, {0, 0, 1});
  fvp::writePose(dir / "pose.yaml", pose);
  const bool same = fvp::readPose(dir / "pose.yaml").isApprox(pose, 1e-12) &&
                    right.projection[3] == -camera.fx() * camera.baseline();
  std::cout << (same ? "consumer ok" : "consumer MISMATCH") << "\n";
  return same ? 0 : 1;
}
