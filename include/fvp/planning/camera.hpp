#pragma once
// What the closed loop needs of a camera: at the robot's current pose, a
// frame. A stereo camera gives a rectified image pair; a robot with its own
// detector and stereo matcher may give the disparity and masks as well, and
// the session then computes only what is missing (fvp/planning/frame_perception.hpp).
// The simulator's camera is fvp::sim::SimCamera; a real one wraps the
// camera driver.

#include <fvp/core/pose.hpp>
#include <opencv2/core.hpp>

namespace fvp {

struct CameraFrame {
  Pose pose = Pose::Identity();  // world <- left optical frame, where the frame was taken
  cv::Mat left;                  // CV_8UC3 BGR, rectified
  cv::Mat right;                 // CV_8UC3 BGR, rectified; may be empty when `disparity` is given
  cv::Mat disparity;             // CV_32FC1 px of the left image (invalid 0), or empty
  cv::Mat mask;                  // CV_16UC1 instance labels, or empty
  double capture_wall_s = 0;     // wall time the camera took (rendering, in simulation)
};

class Camera {
 public:
  virtual ~Camera() = default;
  /// A frame taken where the robot put the camera; `pose` is that pose as
  /// the robot's kinematics give it (a real camera stamps its frame with it).
  virtual CameraFrame capture(const Pose& pose) = 0;
};

}  // namespace fvp
