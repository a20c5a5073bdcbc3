#include "sim_camera.hpp"

#include <fvp/perception/segmentation.hpp>

namespace fvp {

SimCamera::SimCamera(const sim::Scene& scene, const StereoCamera& camera,
                     const sim::RenderOptions& render, const SgbmOptions& sgbm, Rng rng)
    : renderer_(scene), camera_(camera), render_(render), sgbm_(sgbm), rng_(rng) {
  render_.truth = false;  // the planner sees what a real camera would
}

SimFrame SimCamera::capture(const Pose& left_to_world) {
  sim::StereoFrame stereo = renderer_.render(camera_, left_to_world, render_, rng_);
  SimFrame frame;
  frame.left = stereo.left;
  frame.right = stereo.right;
  frame.pose = left_to_world;
  frame.disparity = computeDisparity(frame.left, frame.right, sgbm_);
  frame.mask = segmentFruitlets(frame.left, frame.disparity, camera_);
  return frame;
}

}  // namespace fvp
