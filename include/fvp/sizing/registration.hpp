#pragma once
// Robust global registration of per-frame fruitlet centroids
// (docs/design.md#registration, the paper's eq. 4). Each frame i gets one
// translation offset t_i in its camera frame, so a centroid c (world) becomes
// c + R_i t_i, with R_i the camera-to-world rotation. The offsets minimise
//
//     1/2 sum_{i<j} sum_k sum_l rho(|c_ik + R_i t_i - c_jl - R_j t_j|^2),
//     rho(s) = s0^2 * atan(s / s0^2),
//
// with s0 the scale in metres (scipy's `loss="arctan", f_scale=s0`; Ceres's
// ArctanLoss(s0^2)): pairs much closer than s0 count as least squares, pairs
// much farther than s0 contribute a constant and so do not pull. The frame
// with most centroids is held at zero during the solve, and each other
// offset component is bounded to [-bound, bound] relative to it. Solved with
// Ceres's bounded trust-region minimiser, then refined from that solution at
// a narrower scale, which drops the pull of spurious centroids near a
// fruitlet (the paper has a single stage;
// docs/design.md#two-stage-registration-from-the-mean-frame). The narrow scale follows the data
// (refinementScale): 2 mm for centroids that agree to a fraction of a millimetre, wider for noisier
// ones. The offsets are then reported from the mean frame (meanFrameOffsets), not the fixed one.

#include <Eigen/Core>
#include <fvp/core/option_check.hpp>
#include <optional>
#include <vector>

namespace fvp {

struct RegistrationFrame {
  int frame = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // camera to world
  std::vector<Eigen::Vector3d> centroids;                  // world frame, metres
};

struct RegistrationOptions {
  double bound = 0.01;                 // |offset component| <= bound, metres
  double scale = 0.007;                // s0 of rho, metres
  bool refine = true;                  // the second, narrower stage
  std::optional<double> refine_scale;  // its s0, metres; default: refinementScale()
  int max_iterations = 200;
  std::optional<int> fixed_frame;  // default: the frame with most centroids (lowest id on ties)
  bool mean_frame = true;          // report meanFrameOffsets (false: the fixed frame stays zero)

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void RegistrationOptions::validate() const {
  requireOption("RegistrationOptions", "bound", bound, Range::positive(10));
  requireOption("RegistrationOptions", "scale", scale, Range::positive(10));
  if (refine_scale)
    requireOption("RegistrationOptions", "refine_scale", *refine_scale, Range::positive(10));
  requireOption("RegistrationOptions", "max_iterations", max_iterations, Range::closed(1, 100000));
  if (fixed_frame)
    requireOption("RegistrationOptions", "fixed_frame", *fixed_frame, Range::closed(0, 999999));
}

struct RegistrationResult {
  std::vector<Eigen::Vector3d> offsets;  // per input frame, camera frame, metres
  int fixed_frame = -1;                  // frame id held at zero in the solve (-1: no frames)
  double initial_cost = 0;               // the objective at zero offsets, at the last stage's scale
  double final_cost = 0;                 // ... and at the solution
  int iterations = 0;                    // over both stages
  double refine_scale = 0;               // s0 of the refinement, metres (0: none)
  bool converged = false;
};

/// The frame to hold fixed: most centroids, lowest id among ties; -1 if none.
int defaultFixedFrame(const std::vector<RegistrationFrame>& frames);

/// Solves for the offsets. Frames without centroids (or none at all) keep a
/// zero offset. Throws fvp::Error for a non-positive bound/scale or an unknown
/// fixed frame.
RegistrationResult registerFrames(const std::vector<RegistrationFrame>& frames,
                                  const RegistrationOptions& options = {});

/// The refinement's scale for offsets from the wide stage: 3x the median
/// distance from each centroid to its nearest centroid in each other frame
/// (pairs closer than `scale` only), clamped to [2 mm, scale]; `scale` when no
/// pair is that close.
double refinementScale(const std::vector<RegistrationFrame>& frames,
                       const std::vector<Eigen::Vector3d>& offsets, double scale);

/// The same alignment seen from the mean frame: every offset moved by one
/// common world translation so that the centroid-weighted mean of the world
/// shifts R_i t_i is zero. The objective sees only differences of shifts and
/// does not change. Registered positions become a fruitlet's mean position
/// over the frames rather than its position in the fixed frame, which carries
/// that frame's wind displacement (3-5 mm, up to 1 cm in the simulator).
std::vector<Eigen::Vector3d> meanFrameOffsets(const std::vector<RegistrationFrame>& frames,
                                              const std::vector<Eigen::Vector3d>& offsets);

/// The objective above at the given offsets (one per frame).
double registrationCost(const std::vector<RegistrationFrame>& frames,
                        const std::vector<Eigen::Vector3d>& offsets, double scale);

}  // namespace fvp
