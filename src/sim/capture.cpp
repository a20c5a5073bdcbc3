// Scenes rendered into capture folders, with truth images and previews.
#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/sim/capture.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp::sim {
namespace fs = std::filesystem;
namespace {

void writeFloatTiff(const fs::path& file, const cv::Mat& image) {
  writeAtomic(file, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), image)) throw Error(file, "cannot write TIFF");
  });
}

YAML::Node instanceLegend(const Scene& scene) {
  YAML::Node legend;
  for (const Fruitlet& f : scene.fruitlets) {
    YAML::Node entry;
    entry["instance"] = f.id + 1;
    entry["fruitlet"] = f.id;
    entry["cluster"] = f.cluster;
    entry["color"] = fruitletPalette()[f.color].name;
    entry["diameter_mm"] = f.diameterMm();
    entry["target"] = f.cluster == scene.target_cluster;
    legend["instances"].push_back(entry);
  }
  legend["background"] = 0;
  return legend;
}

YAML::Node windEntry(int frame, const std::vector<Eigen::Vector3d>& offsets) {
  YAML::Node entry;
  entry["frame"] = frame;
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& o : offsets) {
    YAML::Node v(YAML::NodeType::Sequence);
    v.SetStyle(YAML::EmitterStyle::Flow);
    for (int i = 0; i < 3; ++i) v.push_back(o[i]);
    list.push_back(v);
  }
  entry["offsets"] = list;
  return entry;
}

cv::Scalar bgr(const PaletteColor& c) { return cv::Scalar(c.rgb[2], c.rgb[1], c.rgb[0]); }

}  // namespace

void writeSimCapture(const Scene& scene, const StereoCamera& camera, const std::vector<Pose>& poses,
                     const fs::path& root, const CaptureOptions& options,
                     const std::function<void(int, int)>& progress) {
  const auto clashes = [&] {  // frames from first_frame on exist already
    const std::vector<FrameId> existing = CaptureFolder::open(root).frames();
    return !existing.empty() && existing.back() >= options.first_frame;
  };
  if (fs::is_directory(root) && clashes()) {
    if (!options.overwrite)
      throw Error(root, "already holds frame " + frameName(options.first_frame) +
                            " or later (write to a new folder, a later --first-frame, or "
                            "overwrite)");
    // Stale frames of a longer earlier capture must not survive.
    for (const char* part : {"images", "poses", "disparities", "masks", "truth", "preview"})
      fs::remove_all(root / part);
  }
  CaptureFolder folder = CaptureFolder::create(root, camera);
  writeGroundTruth(folder.file("ground_truth.yaml"), groundTruth(scene));
  Renderer renderer(scene);
  RenderOptions render = options.render;
  render.truth = options.truth;
  const Rng rng(options.seed);
  YAML::Node wind_log;
  wind_log["frames"] = YAML::Node(YAML::NodeType::Sequence);
  const int n = static_cast<int>(poses.size());
  for (int i = 0; i < n; ++i) {
    const int id = options.first_frame + i;
    // One stream per frame id: frame k looks the same whatever came before it.
    Rng frame_rng = rng.fork(static_cast<std::uint64_t>(id));
    const StereoFrame frame = renderer.render(camera, poses[i], render, frame_rng);
    folder.writeLeftImage(id, frame.left);
    folder.writeRightImage(id, frame.right);
    folder.writePose(id, poses[i]);
    const std::string name = frameName(id);
    if (options.truth) {
      writeFloatTiff(root / "truth" / "depth" / (name + ".tiff"), frame.depth);
      writeDisparity(root / "truth" / "disparity" / (name + ".tiff"), frame.disparity);
      writeMask(root / "truth" / "instances" / (name + ".png"), frame.instances);
      wind_log["frames"].push_back(windEntry(id, frame.wind));
    }
    if (options.preview)
      writeImage(root / "preview" / (name + ".png"),
                 drawPreview(frame.left, scene, camera, poses[i], frame.wind));
    if (progress) progress(i + 1, n);
  }
  if (options.truth) {
    writeYamlFile(root / "truth" / "instances.yaml", instanceLegend(scene));
    writeYamlFile(root / "truth" / "wind.yaml", wind_log);
  }
}

cv::Mat drawPreview(const cv::Mat& left, const Scene& scene, const StereoCamera& camera,
                    const Pose& left_to_world, const std::vector<Eigen::Vector3d>& wind) {
  cv::Mat out = left.clone();
  const Pose world_to_camera = left_to_world.inverse();
  auto pixel = [&](const Eigen::Vector3d& world, cv::Point2f& p) {
    const Eigen::Vector3d c = world_to_camera * world;
    if (c.z() < 0.02) return false;
    const Eigen::Vector2d uv = camera.project(c);
    p = cv::Point2f(float(uv.x()), float(uv.y()));
    return true;
  };
  for (const Fruitlet& f : scene.fruitlets) {
    const Eigen::Vector3d offset = wind.empty() ? Eigen::Vector3d::Zero() : wind.at(f.cluster);
    const Eigen::Matrix3d R = f.axes();
    // Silhouette = convex hull of projected surface points.
    std::vector<cv::Point2f> points;
    bool visible = true;
    for (int i = 0; i <= 12 && visible; ++i)
      for (int j = 0; j < 24 && visible; ++j) {
        const double theta = M_PI * i / 12, phi = 2 * M_PI * j / 24;
        const Eigen::Vector3d unit(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                   std::cos(theta));
        cv::Point2f p;
        visible = pixel(f.center + offset + R * unit.cwiseProduct(f.radii), p);
        points.push_back(p);
      }
    if (!visible) continue;
    std::vector<cv::Point2f> hull;
    cv::convexHull(points, hull);
    std::vector<cv::Point> polygon(hull.begin(), hull.end());
    const bool target = f.cluster == scene.target_cluster;
    cv::polylines(out, polygon, true, bgr(fruitletPalette()[f.color]), target ? 2 : 1, cv::LINE_AA);
    if (target) {
      cv::Point2f c;
      pixel(f.center + offset, c);
      cv::putText(out, std::to_string(f.id), c + cv::Point2f(-6, 5), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  const double half = 0.5 * scene.tag.size_m;
  std::vector<cv::Point> tag;
  for (const auto& [x, y] : {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
    cv::Point2f p;
    if (pixel(scene.tag.pose * Eigen::Vector3d(x, y, 0), p)) tag.emplace_back(p);
  }
  if (tag.size() == 4) cv::polylines(out, tag, true, cv::Scalar(255, 255, 0), 2, cv::LINE_AA);
  return out;
}

}  // namespace fvp::sim
