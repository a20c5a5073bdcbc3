// Perception against the simulator's exact truth (issue 4, "Must show").
//
// Skipped unless FVP_PERCEPTION_SIM_SCENES=N is set. Then, for scenes
// i = 0..N-1 (topology i % 3, foliage (i / 3) % 3, seed 100 + i), it runs the
// real tools: fvp-sim-scene, fvp-sim-capture --truth (frame 0 frontal at
// 0.38 m, frame 1 from 35 degrees aside), fvp-disparity, fvp-segment
// --centroids and fvp-target, and measures
//   - segmentation: IoU of each >= 80 % visible fruitlet's true instance mask
//     with the best-overlapping predicted mask (all, and within 0.6 m: the
//     flash leaves farther fruitlets too dark for the palette test);
//   - disparity: |SGBM - true| on true fruitlet pixels whose true disparity is
//     inside the searched range (sgbmOptionsFor: 0.25..1 m for the field camera);
//   - centroids: distance between the centroid of a >= 80 % visible
//     fruitlet's predicted mask (SGBM points) and the centroid of its true
//     visible surface points (true depth), for fruitlets inside that range;
//     and the pipeline's centroid (moved to the centre) against the true
//     fruitlet centre;
//   - target (frame 0): the detections assigned to the chosen cluster are all
//     of the true target cluster, and the sphere holds every true target
//     fruitlet centre and no other cluster's.
// Visibility = true visible pixels / pixels of the unoccluded ellipsoid
// silhouette (ray cast here at pixel centres, with the frame's wind offset).
//
//   FVP_PERCEPTION_SIM_SCENES=30 build/tests/fvp_perception_tests --gtest_filter='SimEval*'
// Work folder: FVP_PERCEPTION_SIM_DIR (default BUILD/perception_sim_eval);
// FVP_PERCEPTION_SIM_REUSE=1 keeps existing captures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/io/pose_io.hpp>
#include <fvp/perception/centroids.hpp>
#include <fvp/perception/disparity.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

namespace fvp {
namespace {
namespace fs = std::filesystem;

struct TrueFruitlet {
  int id = 0, cluster = 0;
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;
  Eigen::Vector3d radii;
};

struct TrueScene {
  int target_cluster = 0;
  std::vector<TrueFruitlet> fruitlets;
};

TrueScene readTrueScene(const fs::path& file) {
  const YAML::Node root = loadYamlFile(file);
  TrueScene scene;
  scene.target_cluster = required<int>(root, "target_cluster", file);
  for (const YAML::Node& f : requireKey(root, "fruitlets", file)) {
    TrueFruitlet t;
    t.id = required<int>(f, "id", file);
    t.cluster = required<int>(f, "cluster", file);
    t.centre = requireVector3(f, "center", file);
    const YAML::Node q = requireKey(f, "quaternion", file);
    t.axes = Eigen::Quaterniond(q["w"].as<double>(), q["x"].as<double>(), q["y"].as<double>(),
                                q["z"].as<double>())
                 .normalized()
                 .toRotationMatrix();
    const auto r = required<std::vector<double>>(f, "radii", file);
    t.radii = Eigen::Vector3d(r.at(0), r.at(1), r.at(2));
    scene.fruitlets.push_back(t);
  }
  return scene;
}

// Per frame, the wind offset of each cluster.
std::map<int, std::vector<Eigen::Vector3d>> readWind(const fs::path& file) {
  std::map<int, std::vector<Eigen::Vector3d>> wind;
  for (const YAML::Node& frame : requireKey(loadYamlFile(file), "frames", file)) {
    auto& offsets = wind[required<int>(frame, "frame", file)];
    for (const YAML::Node& o : requireKey(frame, "offsets", file))
      offsets.emplace_back(o[0].as<double>(), o[1].as<double>(), o[2].as<double>());
  }
  return wind;
}

// Pixels whose centre ray hits the ellipsoid (ignoring everything else).
int silhouettePixels(const TrueFruitlet& f, const Eigen::Vector3d& offset,
                     const StereoCamera& camera, const Pose& pose) {
  const Pose to_camera = pose.inverse();
  const Eigen::Vector3d c = to_camera * (f.centre + offset);
  if (c.z() <= 0.02) return 0;
  // Ellipsoid frame scaled to a unit sphere.
  const Eigen::Matrix3d to_unit =
      f.radii.cwiseInverse().asDiagonal() * f.axes.transpose() * to_camera.linear().transpose();
  const Eigen::Vector3d origin = to_unit * (-c);  // camera centre, unit-sphere frame
  const double r = f.radii.maxCoeff();
  const Eigen::Vector2d px = camera.project(c);
  const int reach = static_cast<int>(std::ceil(camera.fx() * r / (c.z() - r))) + 2;
  int count = 0;
  for (int v = std::max(0, int(px.y()) - reach);
       v <= std::min(camera.height() - 1, int(px.y()) + reach); ++v)
    for (int u = std::max(0, int(px.x()) - reach);
         u <= std::min(camera.width() - 1, int(px.x()) + reach); ++u) {
      const Eigen::Vector3d d = to_unit * camera.unproject(u, v, 1.0);
      // |origin + t d| = 1 has a real root.
      const double b = origin.dot(d), a = d.squaredNorm(), k = origin.squaredNorm() - 1.0;
      if (b * b - a * k >= 0) ++count;
    }
  return count;
}

// The disparities fvp-disparity searches by default (sgbmOptionsFor).
std::pair<double, double> searchRange(const StereoCamera& camera) {
  const SgbmOptions options = sgbmOptionsFor(camera);
  return {options.min_disparity + 1.0, options.min_disparity + options.num_disparities - 2.0};
}

// Whether a fruitlet's centre lies at a depth whose disparity SGBM searches
// (with 1 cm to spare for its surface).
bool inRange(const TrueFruitlet& f, const Eigen::Vector3d& offset, const StereoCamera& camera,
             const Pose& pose) {
  const double z = (pose.inverse() * (f.centre + offset)).z();
  const auto range = searchRange(camera);
  return z - 0.01 > camera.depthFromDisparity(range.second) &&
         z + 0.01 < camera.depthFromDisparity(range.first);
}

std::string env(const char* name, const std::string& fallback = "") {
  const char* value = std::getenv(name);
  return value ? value : fallback;
}

void runTool(const std::string& command) {
  const std::string full = std::string(FVP_BINARY_DIR) + "/tools/" + command + " 2>>" +
                           std::string(FVP_BINARY_DIR) + "/perception_sim_eval.log";
  if (std::system(full.c_str()) != 0) throw Error("command failed: " + command);
}

// The frontal view of the target cluster (as fvp::sim::frontalView) and one
// from 35 degrees aside, slightly above.
std::vector<Pose> viewsOf(const GroundTruth& truth, double distance) {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (const auto& f : truth.fruitlets) target += f.center;
  target /= static_cast<double>(truth.fruitlets.size());
  const double a = 35.0 * M_PI / 180.0;
  return {lookAt(target - distance * Eigen::Vector3d::UnitY(), target),
          lookAt(target + distance * Eigen::Vector3d(-std::sin(a), -std::cos(a), 0.1), target)};
}

struct SceneSpec {
  std::string topology, foliage;
  int seed;
  std::string name() const { return topology + "-" + foliage + "-" + std::to_string(seed); }
};

SceneSpec sceneSpec(int i) {
  static const char* topologies[] = {"spindle", "central-leader", "bi-axis"};
  static const char* foliages[] = {"low", "medium", "high"};
  return {topologies[i % 3], foliages[(i / 3) % 3], 100 + i};
}

// Renders one scene and runs the perception tools; returns the capture folder.
fs::path prepare(const SceneSpec& spec, const fs::path& work, bool& target_tool_ok) {
  const fs::path dir = work / spec.name();
  const fs::path capture = dir / "capture";
  const bool reuse = env("FVP_PERCEPTION_SIM_REUSE") == "1" && fs::exists(capture / "masks");
  if (!reuse) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    runTool("fvp-sim-scene --topology " + spec.topology + " --foliage " + spec.foliage +
            " --seed " + std::to_string(spec.seed) + " -o " + (dir / "scene.yaml").string() +
            " --truth " + (dir / "truth.yaml").string());
    writePoseList(dir / "poses.yaml", viewsOf(readGroundTruth(dir / "truth.yaml"), 0.38));
    runTool("fvp-sim-capture --scene " + (dir / "scene.yaml").string() + " --poses " +
            (dir / "poses.yaml").string() + " -o " + capture.string() + " --truth --seed " +
            std::to_string(spec.seed) + " --threads 2");
    runTool("fvp-disparity " + capture.string());
    runTool("fvp-segment --centroids " + capture.string());
  }
  fs::remove(capture / "attention.yaml");
  try {
    runTool("fvp-target " + capture.string() + " --preview " + (dir / "target.png").string());
    target_tool_ok = true;
  } catch (const Error&) {
    target_tool_ok = false;
  }
  return capture;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

double mean(const std::vector<double>& values) {
  return values.empty() ? std::nan("")
                        : std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

double fractionAtMost(const std::vector<double>& values, double limit) {
  if (values.empty()) return std::nan("");
  return static_cast<double>(
             std::count_if(values.begin(), values.end(), [&](double v) { return v <= limit; })) /
         values.size();
}

struct Totals {
  std::vector<double> iou, iou_in_range, iou_near, disparity_error, centroid_error_mm;
  // Distance to the true fruitlet centre: the pipeline's centroid (moved to
  // the centre) and the visible surface's mean (not moved).
  std::vector<double> centre_error_mm, surface_to_true_centre_mm;
  long fruitlet_pixels = 0, valid_fruitlet_pixels = 0;
  int scenes = 0, target_correct = 0, sphere_correct = 0, out_of_range = 0;
  std::ostringstream log;
};

// Mask label with the largest overlap with a boolean region; 0 if none.
int bestLabel(const cv::Mat& labels, const cv::Mat& region) {
  std::map<int, int> overlap;
  for (int v = 0; v < labels.rows; ++v)
    for (int u = 0; u < labels.cols; ++u)
      if (region.at<uint8_t>(v, u) && labels.at<uint16_t>(v, u))
        ++overlap[labels.at<uint16_t>(v, u)];
  int best = 0, most = 0;
  for (const auto& [label, count] : overlap)
    if (count > most) {
      most = count;
      best = label;
    }
  return best;
}

void evaluateFrame(const CaptureFolder& capture, FrameId id, const TrueScene& scene,
                   const std::vector<Eigen::Vector3d>& wind, Totals& totals) {
  const StereoCamera& camera = capture.camera();
  const Pose pose = capture.pose(id);
  const std::string name = frameName(id);
  const cv::Mat instances = readMask(capture.file("truth/instances/" + name + ".png"));
  const cv::Mat true_disparity = readDisparity(capture.file("truth/disparity/" + name + ".tiff"));
  const cv::Mat disparity = capture.disparity(id), labels = capture.mask(id);
  // Disparity error on every true fruitlet pixel with a valid estimate whose
  // true disparity lies inside the search range.
  const auto range = searchRange(camera);
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u) {
      const float t = true_disparity.at<float>(v, u);
      if (!instances.at<uint16_t>(v, u) || !(t > range.first && t < range.second)) continue;
      ++totals.fruitlet_pixels;
      const float d = disparity.at<float>(v, u);
      if (!(d > 0)) continue;
      ++totals.valid_fruitlet_pixels;
      totals.disparity_error.push_back(std::abs(d - true_disparity.at<float>(v, u)));
    }
  // Predicted centroids as the pipeline computes them, but left on the visible
  // surface: compared with the true visible surface's mean below.
  CentroidOptions raw;
  raw.surface_to_centre = false;
  const auto predicted = detectionCentroids(disparity, labels, pose, camera, std::nullopt, raw);
  const auto centres = detectionCentroids(disparity, labels, pose, camera);
  for (const TrueFruitlet& f : scene.fruitlets) {
    const cv::Mat region = instances == f.id + 1;
    const int visible = cv::countNonZero(region);
    if (visible == 0) continue;
    const int full = silhouettePixels(f, wind.at(f.cluster), camera, pose);
    if (full == 0 || visible < 0.8 * full) continue;
    const int label = bestLabel(labels, region);
    const double iou = label ? static_cast<double>(cv::countNonZero(region & (labels == label))) /
                                   cv::countNonZero(region | (labels == label))
                             : 0.0;
    totals.iou.push_back(iou);
    const double centre_depth = (pose.inverse() * (f.centre + wind.at(f.cluster))).z();
    if (centre_depth <= 0.6) totals.iou_near.push_back(iou);
    if (iou < 0.8)
      totals.log << "    frame " << id << " fruitlet " << f.id << ": IoU " << iou << " (" << visible
                 << " px visible of " << full << ", predicted label " << label << " has "
                 << (label ? cv::countNonZero(labels == label) : 0) << " px)\n";
    if (!inRange(f, wind.at(f.cluster), camera, pose)) {
      ++totals.out_of_range;
      continue;
    }
    totals.iou_in_range.push_back(iou);
    // True centroid: the visible surface points at their exact depth.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    const cv::Mat depth = readDisparity(capture.file("truth/depth/" + name + ".tiff"));
    for (int v = 0; v < region.rows; ++v)
      for (int u = 0; u < region.cols; ++u)
        if (region.at<uint8_t>(v, u) && depth.at<float>(v, u) > 0) {
          sum += pose * camera.unproject(u, v, depth.at<float>(v, u));
          ++n;
        }
    const auto it = std::find_if(predicted.begin(), predicted.end(),
                                 [&](const DetectionCentroid& c) { return c.detection == label; });
    const auto centre =
        std::find_if(centres.begin(), centres.end(),
                     [&](const DetectionCentroid& c) { return c.detection == label; });
    if (label && it != predicted.end() && centre != centres.end()) {
      const Eigen::Vector3d true_centre = f.centre + wind.at(f.cluster);
      totals.centre_error_mm.push_back(1000.0 * (centre->position - true_centre).norm());
      totals.surface_to_true_centre_mm.push_back(1000.0 * (it->position - true_centre).norm());
    }
    if (label && n && it != predicted.end()) {
      const double error_mm = 1000.0 * (it->position - sum / n).norm();
      totals.centroid_error_mm.push_back(error_mm);
      if (error_mm > 2.0)
        totals.log << "    frame " << id << " fruitlet " << f.id << ": centroid error " << error_mm
                   << " mm (IoU " << iou << ", " << visible << " px, depth "
                   << (pose.inverse() * (sum / n)).z() << " m, " << it->points << " points)\n";
    } else
      totals.log << "    frame " << id << " fruitlet " << f.id << ": no centroid\n";
  }
}

void evaluateTarget(const CaptureFolder& capture, const TrueScene& scene,
                    const std::vector<Eigen::Vector3d>& wind, bool tool_ok, Totals& totals) {
  bool chosen_ok = false, sphere_ok = false;
  std::string note;
  try {
    const TargetResult result = findTarget(capture.leftImage(0), capture.disparity(0),
                                           capture.mask(0), capture.pose(0), capture.camera());
    const cv::Mat instances = readMask(capture.file("truth/instances/000000.png"));
    int members = 0, wrong = 0;
    for (std::size_t i = 0; i < result.fruitlets.size(); ++i) {
      if (result.clusters.assignment[i] != result.target) continue;
      const int truth_label =
          bestLabel(instances, capture.mask(0) == result.fruitlets[i].detection);
      ++members;
      if (truth_label == 0 || scene.fruitlets.at(truth_label - 1).cluster != scene.target_cluster)
        ++wrong;
    }
    chosen_ok = members > 0 && wrong == 0;
    int missing = 0, intruders = 0;
    for (const TrueFruitlet& f : scene.fruitlets) {
      const bool inside = result.region.contains(f.centre + wind.at(f.cluster));
      if (f.cluster == scene.target_cluster && !inside) ++missing;
      if (f.cluster != scene.target_cluster && inside) ++intruders;
    }
    sphere_ok = missing == 0 && intruders == 0;
    // The tool wrote the same region.
    const bool same = tool_ok && capture.hasAttention() &&
                      (capture.attention().center - result.region.center).norm() < 1e-6;
    std::ostringstream s;
    s << members << " chosen (" << wrong << " wrong), radius " << result.region.radius
      << ", missing " << missing << ", intruders " << intruders << (same ? "" : ", TOOL DIFFERS");
    note = s.str();
    if (!same) chosen_ok = sphere_ok = false;
  } catch (const Error& e) {
    note = std::string("error: ") + e.what();
  }
  totals.target_correct += chosen_ok;
  totals.sphere_correct += sphere_ok;
  totals.log << "    target: " << (chosen_ok ? "right" : "WRONG") << ", sphere "
             << (sphere_ok ? "ok" : "BAD") << ": " << note << "\n";
}

TEST(SimEvaluation, PerceptionAgainstTruth) {
  const std::string count = env("FVP_PERCEPTION_SIM_SCENES");
  if (count.empty()) GTEST_SKIP() << "set FVP_PERCEPTION_SIM_SCENES=N to run";
  if (!fs::exists(fs::path(FVP_BINARY_DIR) / "tools" / "fvp-sim-capture"))
    GTEST_SKIP() << "fvp-sim-capture is not built";
  const int scenes = std::stoi(count);
  const fs::path work = env("FVP_PERCEPTION_SIM_DIR", FVP_BINARY_DIR "/perception_sim_eval");
  Totals totals;
  for (int i = 0; i < scenes; ++i) {
    const SceneSpec spec = sceneSpec(i);
    bool tool_ok = false;
    const fs::path root = prepare(spec, work, tool_ok);
    const CaptureFolder capture = CaptureFolder::open(root);
    const TrueScene scene = readTrueScene(root.parent_path() / "scene.yaml");
    const auto wind = readWind(root / "truth" / "wind.yaml");
    const std::size_t before = totals.iou.size();
    for (FrameId id : capture.frames(Stream::LeftImage))
      evaluateFrame(capture, id, scene, wind.at(id), totals);
    totals.log << spec.name() << ": " << totals.iou.size() - before
               << " fruitlets >= 80% visible\n";
    evaluateTarget(capture, scene, wind.at(0), tool_ok, totals);
    ++totals.scenes;
  }
  std::ostringstream summary;
  summary << std::fixed << std::setprecision(3) << totals.log.str() << "scenes " << totals.scenes
          << "\nsegmentation: mean IoU " << mean(totals.iou) << " over " << totals.iou.size()
          << " fruitlets >= 80% visible (min "
          << (totals.iou.empty() ? 0 : *std::min_element(totals.iou.begin(), totals.iou.end()))
          << "); within the SGBM depth range: " << mean(totals.iou_in_range) << " over "
          << totals.iou_in_range.size()
          << "; within 0.6 m (the map's range): " << mean(totals.iou_near) << " over "
          << totals.iou_near.size() << "\ndisparity: median |error| "
          << median(totals.disparity_error) << " px, mean " << mean(totals.disparity_error)
          << " px, on " << totals.valid_fruitlet_pixels << " of " << totals.fruitlet_pixels
          << " in-range true fruitlet pixels with an estimate\ncentroids: median error "
          << median(totals.centroid_error_mm) << " mm, mean " << mean(totals.centroid_error_mm)
          << " mm, max "
          << (totals.centroid_error_mm.empty() ? 0
                                               : *std::max_element(totals.centroid_error_mm.begin(),
                                                                   totals.centroid_error_mm.end()))
          << " mm, <= 2 mm: " << fractionAtMost(totals.centroid_error_mm, 2.0) << ", over "
          << totals.centroid_error_mm.size() << " fruitlets within the SGBM depth range ("
          << totals.out_of_range << " others)\ncentres: median distance to the true centre "
          << median(totals.centre_error_mm)
          << " mm (visible-surface mean: " << median(totals.surface_to_true_centre_mm)
          << " mm), <= 2 mm: " << fractionAtMost(totals.centre_error_mm, 2.0)
          << "\ntarget: chosen right in " << totals.target_correct << "/" << totals.scenes
          << ", sphere right in " << totals.sphere_correct << "/" << totals.scenes << "\n";
  std::cout << summary.str();
  std::ofstream(work / "summary.txt") << summary.str();

  // Issue 4's floors hold for the 30-scene study; a small run (CI) checks
  // sanity floors and allows one target miss.
  const bool study = scenes >= 30;
  EXPECT_GE(mean(totals.iou_near), 0.9);
  EXPECT_LE(median(totals.disparity_error), study ? 0.5 : 0.8);
  EXPECT_LE(median(totals.centroid_error_mm), 2.0);
  EXPECT_LT(median(totals.centre_error_mm), median(totals.surface_to_true_centre_mm));
  EXPECT_GE(totals.target_correct, study ? scenes - scenes / 30 : scenes - 1);
  EXPECT_GE(totals.sphere_correct, study ? scenes - 3 * scenes / 30 : scenes - 1);
}

}  // namespace
}  // namespace fvp
