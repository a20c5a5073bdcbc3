#pragma once
// The simulator's camera for the closed loop: renders a stereo pair of the
// scene with wind and noise where the robot put the camera. Matching and
// segmentation are left to the session, as with a real stereo camera.

#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/planning/camera.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>

namespace fvp::sim {

class SimCamera : public Camera {
 public:
  /// Frame k draws its wind and noise from Rng(seed).fork(k), as
  /// fvp-sim-capture does (sessionCaptureSeed gives a session's seed).
  SimCamera(const Scene& scene, const StereoCamera& camera, const RenderOptions& render,
            std::uint64_t seed);

  CameraFrame capture(const Pose& pose) override;
  /// The id the next capture renders as (e.g. 0 again for each try of a first view).
  void setNextFrame(int frame) { next_frame_ = frame; }

 private:
  Renderer renderer_;
  StereoCamera camera_;
  RenderOptions render_;
  Rng rng_;
  int next_frame_ = 0;
};

}  // namespace fvp::sim
