#pragma once
// The perception of the closed loop: what a camera frame lacks, computed.
// Disparity by SGBM (after the initial view only inside the image box of the
// Attention Region grown by a margin, and only for depths within the map's
// integration range: SGBM on a whole 1440x1080 frame is the slowest part of a
// step), masks by the HSV palette + DBSCAN segmentation.

#include <fvp/core/attention_region.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/perception/disparity.hpp>
#include <fvp/planning/camera.hpp>
#include <optional>

namespace fvp {

class FramePerception {
 public:
  FramePerception(const StereoCamera& camera, const SgbmOptions& sgbm)
      : camera_(camera), sgbm_(sgbm) {}

  /// From now on, match stereo only inside the image box of `region` grown
  /// by `margin` metres (the rest of the disparity stays 0), and only from
  /// `min_disparity` up.
  void focusOn(const AttentionRegion& region, double margin, int min_disparity);

  /// Fills in `frame`'s disparity (needs the right image) and mask when they
  /// are empty; returns the wall seconds it took. fvp::Error when the
  /// disparity is missing and there is no right image to match.
  double complete(CameraFrame& frame) const;

  const SgbmOptions& sgbm() const { return sgbm_; }

 private:
  StereoCamera camera_;
  SgbmOptions sgbm_;
  std::optional<AttentionRegion> focus_;
};

}  // namespace fvp
