#pragma once
// Viewpoint sampling (docs/design.md#viewpoint-sampling): candidates on
// partial spheres around targets, the camera looking at the target.
//
// Every cap is centred on `axis`, the direction from the scene toward the
// robot (the robot cannot see a cluster from inside the tree), and the
// candidates outside the workspace tree are discarded by keepInWorkspace.

#include <Eigen/Core>
#include <cstddef>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/planning/candidate.hpp>
#include <vector>

namespace fvp {

class WorkspaceTree;

struct SamplingConfig {
  /// FVP family: distance from each target to the camera (metres). The field
  /// camera with 320 SGBM disparities sees depths >= 0.33 m.
  double sensor_distance = 0.40;
  /// RVP: distance drawn uniformly in [min_distance, max_distance].
  double min_distance = 0.30;
  double max_distance = 0.50;
  /// Half-angle of every partial sphere around `axis`, radians.
  double cap_half_angle = 1.0471975511965976;  // 60 degrees
  /// FVP family: Fibonacci points per target, and targets used per round (a
  /// random subset when there are more frontier targets).
  int points_per_target = 8;
  int max_targets = 16;
  /// Points of the fallback Fibonacci cap around the Attention Region centre
  /// (no ROI frontier yet).
  int fallback_points = 48;
  /// RVP and RS: candidates drawn per round.
  int random_candidates = 64;
  /// RS and EDS: distance of the partial sphere from the Attention Region centre.
  double sphere_distance = 0.40;
  /// EDS: viewpoints evenly spaced on that sphere, visited in order.
  int sphere_points = 12;
};

/// FVP: up to max_targets targets (all when fewer, else a random subset in
/// input order), each with a Fibonacci cap of points_per_target viewpoints at
/// sensor_distance. The spiral of each cap gets a random phase so that a
/// resampling round proposes new viewpoints.
std::vector<Candidate> sampleFibonacciAroundTargets(const std::vector<Eigen::Vector3d>& targets,
                                                    const SamplingConfig& config,
                                                    const Eigen::Vector3d& axis, Rng& rng);

/// FVP fallback without ROI frontiers: a Fibonacci cap of fallback_points
/// viewpoints at sensor_distance around the Attention Region centre.
std::vector<Candidate> sampleAroundRegion(const AttentionRegion& attention,
                                          const SamplingConfig& config, const Eigen::Vector3d& axis,
                                          Rng& rng);

/// RVP (Zaenker et al.): random_candidates times, a random target, a random
/// direction on the cap and a random distance in [min_distance, max_distance].
std::vector<Candidate> sampleRandomAroundTargets(const std::vector<Eigen::Vector3d>& targets,
                                                 const SamplingConfig& config,
                                                 const Eigen::Vector3d& axis, Rng& rng);

/// RS: random_candidates viewpoints uniform on the cap at sphere_distance
/// from the Attention Region centre, looking at it.
std::vector<Candidate> sampleRandomOnSphere(const AttentionRegion& attention,
                                            const SamplingConfig& config,
                                            const Eigen::Vector3d& axis, Rng& rng);

/// EDS: sphere_points viewpoints of the Fibonacci cap (phase 0) at
/// sphere_distance from the Attention Region centre, in spiral order.
std::vector<Candidate> evenSphereViewpoints(const AttentionRegion& attention,
                                            const SamplingConfig& config,
                                            const Eigen::Vector3d& axis);

/// Removes the candidates whose camera position lies outside the workspace
/// tree (order kept). Returns how many were removed.
std::size_t keepInWorkspace(std::vector<Candidate>& candidates, const WorkspaceTree& workspace);

/// The camera pose at `eye` looking at `target` (fvp::lookAt, image up = world z).
Candidate makeCandidate(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int index);

}  // namespace fvp
