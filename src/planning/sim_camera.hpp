#pragma once
// The simulated camera pipeline of a session (not charged to the budget):
// render a stereo pair with wind and noise, SGBM disparity, fruitlet
// segmentation. Private to the planning module.

#include <fvp/core/attention_region.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/perception/disparity.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>
#include <opencv2/core.hpp>
#include <optional>

namespace fvp {

struct SimFrame {
  cv::Mat left, right;  // CV_8UC3 BGR
  cv::Mat disparity;    // CV_32FC1
  cv::Mat mask;         // CV_16UC1 instance labels
  Pose pose = Pose::Identity();
  double render_wall_s = 0, perception_wall_s = 0;  // wall time of the two stages
};

class SimCamera {
 public:
  SimCamera(const sim::Scene& scene, const StereoCamera& camera, const sim::RenderOptions& render,
            const SgbmOptions& sgbm, Rng rng);

  SimFrame capture(const Pose& left_to_world);
  /// From now on, match stereo only inside the image box of `region` grown
  /// by `margin` metres (the rest of the disparity stays 0): the planner and
  /// sizing only use what lies in or in front of the Attention Region, and
  /// SGBM on the whole 1440x1080 frame is the slowest part of a step.
  /// Also search disparities only from `min_disparity` up (what lies beyond
  /// the map's integration range is dropped anyway).
  void focusOn(const AttentionRegion& region, double margin, int min_disparity);
  const StereoCamera& camera() const { return camera_; }

 private:
  sim::Renderer renderer_;
  StereoCamera camera_;
  sim::RenderOptions render_;
  SgbmOptions sgbm_;
  Rng rng_;
  std::optional<AttentionRegion> focus_;
};

}  // namespace fvp
