#include <fvp/planning/budget.hpp>
#include <fvp/sim/sim_camera.hpp>

namespace fvp::sim {

SimCamera::SimCamera(const Scene& scene, const StereoCamera& camera, const RenderOptions& render,
                     std::uint64_t seed)
    : renderer_(scene), camera_(camera), render_(render), rng_(seed) {
  render_.truth = false;  // the planner sees what a real camera would
}

CameraFrame SimCamera::capture(const Pose& pose) {
  const Stopwatch render;
  Rng frame_rng = rng_.fork(static_cast<std::uint64_t>(next_frame_++));
  StereoFrame stereo = renderer_.render(camera_, pose, render_, frame_rng);
  CameraFrame frame;
  frame.pose = pose;
  frame.left = stereo.left;
  frame.right = stereo.right;
  frame.capture_wall_s = render.seconds();
  return frame;
}

}  // namespace fvp::sim
