#pragma once
// The simulated camera pipeline of a session (not charged to the budget):
// render a stereo pair with wind and noise, SGBM disparity, fruitlet
// segmentation. Private to the planning module.

#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/perception/disparity.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>

#include <opencv2/core.hpp>

namespace fvp {

struct SimFrame {
  cv::Mat left, right;  // CV_8UC3 BGR
  cv::Mat disparity;    // CV_32FC1
  cv::Mat mask;         // CV_16UC1 instance labels
  Pose pose = Pose::Identity();
};

class SimCamera {
 public:
  SimCamera(const sim::Scene& scene, const StereoCamera& camera, const sim::RenderOptions& render,
            const SgbmOptions& sgbm, Rng rng);

  SimFrame capture(const Pose& left_to_world);
  const StereoCamera& camera() const { return camera_; }

 private:
  sim::Renderer renderer_;
  StereoCamera camera_;
  sim::RenderOptions render_;
  SgbmOptions sgbm_;
  Rng rng_;
};

}  // namespace fvp
