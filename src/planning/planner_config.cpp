#include <cmath>
#include <cstdlib>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/map/map_bounds.hpp>
#include <fvp/planning/planner_config.hpp>
#include <sstream>

namespace fvp {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// An optional key, kept in its documented range (docs/input-limits.md): the
// upper bounds keep a config from asking for more candidates, rays or
// attempts than a run can hold in memory or finish.
template <typename T>
void read(const YAML::Node& node, const char* key, T& value, const Range& range,
          const std::filesystem::path& what) {
  value = optional<T>(node, key, value, what);
  const std::string problem = rangeProblem(static_cast<double>(value), range);
  if (!problem.empty()) throw Error(what, std::string("'") + key + "' " + problem);
}

const Range kMetres = Range::positive(100);
const Range kCount = Range::closed(1, 100000);

void requirePositive(double value, const char* key, const std::filesystem::path& what) {
  if (!(value > 0)) throw Error(what, std::string("'") + key + "' must be positive");
}

// A section of the config: absent, empty, or a mapping (a scalar or a list
// there is an error naming the key, not a yaml-cpp exception).
YAML::Node section(const YAML::Node& root, const char* key, const std::filesystem::path& what) {
  const YAML::Node node = root[key];
  if (node && !node.IsNull() && !node.IsMap())
    throw Error(what, std::string("'") + key + "' must be a mapping of keys to values");
  return node;
}

void readMap(const YAML::Node& node, MapConfig& map, const std::filesystem::path& what) {
  if (!node) return;
  if (node["mode"]) {
    try {
      map.mode = parseMapMode(required<std::string>(node, "mode", what));
    } catch (const Error& e) {
      throw Error(what, e.problem());
    }
  }
  read(node, "coarse_resolution", map.coarse_resolution, mapResolutionRange(), what);
  read(node, "fine_resolution", map.fine_resolution, mapResolutionRange(), what);
  read(node, "max_range", map.max_range, Range::closed(-1e6, 1e6), what);
  requirePositive(map.coarse_resolution, "coarse_resolution", what);
  requirePositive(map.fine_resolution, "fine_resolution", what);
}

void readSampling(const YAML::Node& node, SamplingConfig& s, const std::filesystem::path& what) {
  if (!node) return;
  read(node, "sensor_distance", s.sensor_distance, kMetres, what);
  read(node, "min_distance", s.min_distance, kMetres, what);
  read(node, "max_distance", s.max_distance, kMetres, what);
  double half_angle_deg = s.cap_half_angle / kDegree;
  read(node, "cap_half_angle_deg", half_angle_deg, Range{0, 180, true, false}, what);
  s.cap_half_angle = half_angle_deg * kDegree;
  read(node, "points_per_target", s.points_per_target, kCount, what);
  read(node, "max_targets", s.max_targets, kCount, what);
  read(node, "fallback_points", s.fallback_points, Range::closed(0, 100000), what);
  read(node, "random_candidates", s.random_candidates, Range::closed(0, 100000), what);
  read(node, "sphere_distance", s.sphere_distance, kMetres, what);
  read(node, "sphere_points", s.sphere_points, kCount, what);
  requirePositive(s.sensor_distance, "sensor_distance", what);
  requirePositive(s.min_distance, "min_distance", what);
  requirePositive(s.sphere_distance, "sphere_distance", what);
  if (s.max_distance < s.min_distance) throw Error(what, "'max_distance' is below 'min_distance'");
  if (!(half_angle_deg > 0 && half_angle_deg <= 180))
    throw Error(what, "'cap_half_angle_deg' must be in (0, 180]");
}

void readGain(const YAML::Node& node, GainConfig& g, const std::filesystem::path& what) {
  if (!node) return;
  read(node, "rays_x", g.rays_x, Range::closed(1, 4096), what);
  read(node, "rays_y", g.rays_y, Range::closed(1, 4096), what);
  read(node, "max_range", g.max_range, kMetres, what);
  if (g.rays_x < 1 || g.rays_y < 1) throw Error(what, "'rays_x' and 'rays_y' must be >= 1");
  requirePositive(g.max_range, "gain max_range", what);
}

void readWholeView(const YAML::Node& node, WholeViewConfig& w, const std::filesystem::path& what) {
  if (!node) return;
  read(node, "lambda", w.lambda, Range::closed(0, 1e6), what);
  if (node["exploration"]) {
    const std::string e = required<std::string>(node, "exploration", what);
    if (e != "attention" && e != "unknown")
      throw Error(what, "'exploration' must be attention or unknown");
    w.unknown_exploration = e == "unknown";
  }
  read(node, "whole_threshold", w.whole_threshold, Range::closed(0, 1), what);
  read(node, "unknown_free_path", w.visibility.unknown_free_path, Range::positive(1e6), what);
  read(node, "unknown_depth", w.visibility.unknown_depth, Range::nonNegative(100), what);
  read(node, "min_views", w.min_views, Range::closed(0, 1000), what);
  read(node, "view_gain", w.view_gain, Range::closed(0, 1e6), what);
  read(node, "detect_pixels", w.detect_pixels, Range::closed(0, 1e8), what);
  read(node, "region_points", w.region_points, Range::closed(0, 100000), what);
  double spread_deg = w.missed_view_spread / kDegree;
  read(node, "missed_view_spread_deg", spread_deg, Range::closed(0, 180), what);
  w.missed_view_spread = spread_deg * kDegree;
  read(node, "surface_samples", w.visibility.surface_samples, Range::closed(1, 4096), what);
  read(node, "exclusion_margin", w.visibility.exclusion_margin, Range::closed(0, 0.1), what);
}

PlannerConfig fromNode(const YAML::Node& root, const std::filesystem::path& what) {
  if (!root.IsMap()) throw Error(what, "a planner config must be a YAML map");
  PlannerConfig c;
  c.name = required<std::string>(root, "name", what);
  c.description = optional<std::string>(root, "description", "", what);
  try {
    c.sampler = parseSampler(required<std::string>(root, "sampler", what));
    c.gain_kind =
        parseGain(optional<std::string>(root, "information_gain", gainName(c.gain_kind), what));
  } catch (const Error& e) {
    throw Error(what, e.problem());
  }
  readMap(section(root, "map", what), c.map, what);
  readSampling(section(root, "sampling", what), c.sampling, what);
  readGain(section(root, "gain", what), c.gain, what);
  if (const YAML::Node u = section(root, "utility", what)) {
    read(u, "alpha", c.alpha, Range::closed(0, 1e6), what);
    read(u, "threshold", c.threshold, Range::finite(), what);
  }
  if (const YAML::Node m = section(root, "motion", what))
    read(m, "max_attempts", c.max_attempts, kCount, what);
  if (section(root, "whole_view", what) && c.gain_kind != GainKind::WholeView)
    throw Error(what, "'whole_view' needs information_gain: whole_view");
  readWholeView(section(root, "whole_view", what), c.whole_view, what);
  c.whole_view.visibility.max_range = c.gain.max_range;
  if (c.max_attempts < 1) throw Error(what, "'max_attempts' must be >= 1");
  const bool roi = c.sampler == SamplerKind::RoiFibonacci || c.sampler == SamplerKind::RoiRandom;
  if (roi && !c.usesGain()) throw Error(what, "an ROI sampler needs an information_gain");
  return c;
}

std::filesystem::path sourceDataDir() {
#ifdef FVP_PLANNING_SOURCE_DATA_DIR
  return FVP_PLANNING_SOURCE_DATA_DIR;
#else
  return {};
#endif
}

std::filesystem::path installDataDir() {
#ifdef FVP_PLANNING_INSTALL_DATA_DIR
  return FVP_PLANNING_INSTALL_DATA_DIR;
#else
  return {};
#endif
}

}  // namespace

const char* samplerName(SamplerKind kind) {
  switch (kind) {
    case SamplerKind::RoiFibonacci:
      return "roi_fibonacci";
    case SamplerKind::RoiRandom:
      return "roi_random";
    case SamplerKind::RandomSphere:
      return "random_sphere";
    case SamplerKind::EvenSphere:
      return "even_sphere";
  }
  return "?";
}

SamplerKind parseSampler(const std::string& name) {
  for (SamplerKind k : {SamplerKind::RoiFibonacci, SamplerKind::RoiRandom,
                        SamplerKind::RandomSphere, SamplerKind::EvenSphere})
    if (name == samplerName(k)) return k;
  throw Error("unknown sampler '" + name +
              "' (roi_fibonacci, roi_random, random_sphere, even_sphere)");
}

const char* gainName(GainKind kind) {
  switch (kind) {
    case GainKind::Attention:
      return "attention";
    case GainKind::Unknown:
      return "unknown";
    case GainKind::WholeView:
      return "whole_view";
    case GainKind::None:
      return "none";
  }
  return "?";
}

GainKind parseGain(const std::string& name) {
  for (GainKind k : {GainKind::Attention, GainKind::Unknown, GainKind::WholeView, GainKind::None})
    if (name == gainName(k)) return k;
  throw Error("unknown information_gain '" + name + "' (attention, unknown, whole_view, none)");
}

PlannerConfig loadPlannerConfig(const std::filesystem::path& file) {
  return withFile(file, [&] { return fromNode(loadYamlFile(file), file); });
}

PlannerConfig parsePlannerConfig(const std::string& yaml, const std::filesystem::path& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(what, std::string("invalid YAML: ") + e.what());
  }
  return withFile(what, [&] { return fromNode(root, what); });
}

std::string plannerConfigToYaml(const PlannerConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << c.name;
  out << YAML::Key << "description" << YAML::Value << c.description;
  out << YAML::Key << "sampler" << YAML::Value << samplerName(c.sampler);
  out << YAML::Key << "information_gain" << YAML::Value << gainName(c.gain_kind);
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << mapModeName(c.map.mode);
  out << YAML::Key << "coarse_resolution" << YAML::Value << c.map.coarse_resolution;
  out << YAML::Key << "fine_resolution" << YAML::Value << c.map.fine_resolution;
  out << YAML::Key << "max_range" << YAML::Value << c.map.max_range;
  out << YAML::EndMap;
  const SamplingConfig& s = c.sampling;
  out << YAML::Key << "sampling" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sensor_distance" << YAML::Value << s.sensor_distance;
  out << YAML::Key << "min_distance" << YAML::Value << s.min_distance;
  out << YAML::Key << "max_distance" << YAML::Value << s.max_distance;
  out << YAML::Key << "cap_half_angle_deg" << YAML::Value << s.cap_half_angle / kDegree;
  out << YAML::Key << "points_per_target" << YAML::Value << s.points_per_target;
  out << YAML::Key << "max_targets" << YAML::Value << s.max_targets;
  out << YAML::Key << "fallback_points" << YAML::Value << s.fallback_points;
  out << YAML::Key << "random_candidates" << YAML::Value << s.random_candidates;
  out << YAML::Key << "sphere_distance" << YAML::Value << s.sphere_distance;
  out << YAML::Key << "sphere_points" << YAML::Value << s.sphere_points;
  out << YAML::EndMap;
  out << YAML::Key << "gain" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rays_x" << YAML::Value << c.gain.rays_x;
  out << YAML::Key << "rays_y" << YAML::Value << c.gain.rays_y;
  out << YAML::Key << "max_range" << YAML::Value << c.gain.max_range;
  out << YAML::EndMap;
  out << YAML::Key << "utility" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "alpha" << YAML::Value << c.alpha;
  out << YAML::Key << "threshold" << YAML::Value << c.threshold;
  out << YAML::EndMap;
  out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_attempts" << YAML::Value << c.max_attempts;
  out << YAML::EndMap;
  if (c.gain_kind == GainKind::WholeView) {
    const WholeViewConfig& w = c.whole_view;
    out << YAML::Key << "whole_view" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "lambda" << YAML::Value << w.lambda;
    out << YAML::Key << "exploration" << YAML::Value
        << (w.unknown_exploration ? "unknown" : "attention");
    out << YAML::Key << "whole_threshold" << YAML::Value << w.whole_threshold;
    out << YAML::Key << "unknown_free_path" << YAML::Value << w.visibility.unknown_free_path;
    out << YAML::Key << "unknown_depth" << YAML::Value << w.visibility.unknown_depth;
    out << YAML::Key << "min_views" << YAML::Value << w.min_views;
    out << YAML::Key << "view_gain" << YAML::Value << w.view_gain;
    out << YAML::Key << "detect_pixels" << YAML::Value << w.detect_pixels;
    out << YAML::Key << "region_points" << YAML::Value << w.region_points;
    out << YAML::Key << "missed_view_spread_deg" << YAML::Value << w.missed_view_spread / kDegree;
    out << YAML::Key << "surface_samples" << YAML::Value << w.visibility.surface_samples;
    out << YAML::Key << "exclusion_margin" << YAML::Value << w.visibility.exclusion_margin;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::filesystem::path> dataDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("FVP_DATA_DIR"); env && *env) dirs.emplace_back(env);
  if (!sourceDataDir().empty()) dirs.push_back(sourceDataDir());
  if (!installDataDir().empty()) dirs.push_back(installDataDir());
  return dirs;
}

std::filesystem::path findDataFile(const std::filesystem::path& relative) {
  std::string tried;
  for (const auto& dir : dataDirectories()) {
    const auto candidate = dir / relative;
    if (std::filesystem::is_regular_file(candidate)) return candidate;
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw Error(relative, "not found in the data directories (" + tried + ")");
}

std::filesystem::path findPlannerConfig(const std::string& name_or_path) {
  if (std::filesystem::is_regular_file(name_or_path)) return name_or_path;
  const bool looks_like_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
  if (looks_like_path) throw Error(name_or_path, "no such file");
  try {
    return findDataFile(std::filesystem::path("configs") / (name_or_path + ".yaml"));
  } catch (const Error& e) {
    throw Error(name_or_path, "no such planner: " + e.problem());
  }
}

const std::vector<std::string>& tableOneVariants() {
  static const std::vector<std::string> names = {"fvp",    "nag-fvp", "sm-fvp-lr", "sm-fvp-hr",
                                                 "rvp-lr", "rvp-hr",  "rs",        "eds"};
  return names;
}

}  // namespace fvp
