#pragma once
// A planner variant of the paper's Table I (docs/design.md#planner-variants),
// as loaded from data/configs/<name>.yaml:
//
//   name: fvp
//   description: one line
//   sampler: roi_fibonacci | roi_random | random_sphere | even_sphere
//   information_gain: attention | unknown | whole_view | none
//   map: {mode: dual | single_coarse | single_fine, coarse_resolution, fine_resolution,
//         max_range}
//   sampling: {sensor_distance, min_distance, max_distance, cap_half_angle_deg,
//              points_per_target, max_targets, fallback_points, random_candidates,
//              sphere_distance, sphere_points}
//   gain: {rays_x, rays_y, max_range}
//   utility: {alpha, threshold}
//   motion: {max_attempts}
//   whole_view: {lambda, exploration: attention | unknown, whole_threshold,
//                unknown_free_path, unknown_depth, min_views, view_gain, detect_pixels,
//                region_points, surface_samples, exclusion_margin}
//                (information_gain: whole_view only)
//
// Every key but name and sampler is optional (defaults below).

#include <filesystem>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/information_gain.hpp>
#include <fvp/planning/sampling.hpp>
#include <fvp/planning/whole_view_gain.hpp>
#include <string>
#include <vector>

namespace fvp {

enum class SamplerKind {
  RoiFibonacci,  // FVP family: Fibonacci caps around ROI frontier targets
  RoiRandom,     // RVP: random target, random direction and distance
  RandomSphere,  // RS: random viewpoints on a partial sphere around the Attention Region
  EvenSphere,    // EDS: evenly spaced viewpoints on that sphere, in order
};
enum class GainKind {
  Attention,  // FVP's attention IG
  Unknown,    // unobserved-voxel IG (NAG-FVP, RVP)
  WholeView,  // fvp-whole: whole-view gain + attention IG per second (whole_view_gain.hpp)
  None,       // naive samplers: no IG
};

/// "roi_fibonacci", ... / "attention", ...; the parsers throw fvp::Error.
const char* samplerName(SamplerKind kind);
SamplerKind parseSampler(const std::string& name);
const char* gainName(GainKind kind);
GainKind parseGain(const std::string& name);

struct PlannerConfig {
  std::string name = "fvp";
  std::string description;
  SamplerKind sampler = SamplerKind::RoiFibonacci;
  GainKind gain_kind = GainKind::Attention;
  MapConfig map;
  SamplingConfig sampling;
  GainConfig gain;
  double alpha = 0.2;          // utility cost weight, per metre
  double threshold = 0.0;      // a candidate is tried only when its utility is above this
  int max_attempts = 16;       // IK + motion-planning attempts per heap before resampling
  WholeViewConfig whole_view;  // GainKind::WholeView

  /// Whether the variant ranks candidates by utility (IG variants).
  bool usesGain() const { return gain_kind != GainKind::None; }
};

/// Parses a variant file; fvp::Error naming the file on bad content.
PlannerConfig loadPlannerConfig(const std::filesystem::path& file);
/// The same from YAML text (`what` names it in errors).
PlannerConfig parsePlannerConfig(const std::string& yaml, const std::filesystem::path& what);
/// The YAML text of a config (loadPlannerConfig reads it back equal).
std::string plannerConfigToYaml(const PlannerConfig& config);

/// The folders searched for data files, in order: $FVP_DATA_DIR, the source
/// tree's data/ (when built from source), the installed share/fvp.
std::vector<std::filesystem::path> dataDirectories();
/// `relative` (e.g. "robots/ur5_slider.urdf") in the first data directory
/// holding it; fvp::Error listing the folders searched otherwise.
std::filesystem::path findDataFile(const std::filesystem::path& relative);

/// A --planner argument: an existing file path, or NAME for configs/NAME.yaml
/// in the data directories. fvp::Error listing what was tried otherwise.
std::filesystem::path findPlannerConfig(const std::string& name_or_path);

/// The eight variants of Table I, in the paper's order.
const std::vector<std::string>& tableOneVariants();

}  // namespace fvp
