#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/perception/centroids.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <limits>

namespace fvp {

std::vector<TrackedDetection> FruitletTracker::addFrame(
    const cv::Mat& disparity, const cv::Mat& mask, const Pose& pose, const StereoCamera& camera,
    const std::optional<AttentionRegion>& attention) {
  mergeOverlapping();
  const Pose world_to_camera = pose.inverse();
  std::vector<TrackedDetection> detections;
  for (const DetectionCentroid& c : detectionCentroids(disparity, mask, pose, camera, attention)) {
    const double depth = (world_to_camera * c.position).z();
    detections.push_back(
        {c.detection, c.position, c.radius_px * depth / camera.fx(), depth, c.pixels, -1});
  }

  std::vector<Eigen::Vector3d> centres, positions;
  for (const FruitletTrack& t : tracks_) centres.push_back(t.sphere.centre);
  for (const TrackedDetection& d : detections) positions.push_back(d.position);
  const Eigen::Vector3d offset = frameOffset(centres, positions, options_);
  for (Eigen::Vector3d& p : positions) p += offset;
  const std::vector<int> match = associateNearest(centres, positions, options_.gate);

  for (std::size_t i = 0; i < detections.size(); ++i) {
    TrackedDetection& d = detections[i];
    const double radius = std::clamp(d.radius, options_.min_radius, options_.max_radius);
    if (match[i] < 0) {
      d.track = static_cast<int>(tracks_.size());
      tracks_.push_back({{positions[i], radius}, 0.0, 1, {}});
      continue;
    }
    d.track = match[i];
    FruitletTrack& t = tracks_[static_cast<std::size_t>(match[i])];
    t.sphere.centre = (t.sphere.centre * t.views + positions[i]) / (t.views + 1);
    t.sphere.radius = std::max(t.sphere.radius, radius);
    ++t.views;
  }
  return detections;
}

void FruitletTracker::mergeOverlapping() {
  std::vector<FruitletSphere> spheres;
  for (const FruitletTrack& t : tracks_) spheres.push_back(t.sphere);
  const auto pairs = overlappingTracks(spheres, options_.merge_fraction);
  if (pairs.empty()) return;
  std::vector<bool> merged(tracks_.size(), false);
  for (const auto& [kept, gone] : pairs) {
    FruitletTrack& a = tracks_[kept];
    const FruitletTrack& b = tracks_[gone];
    a.sphere.centre = (a.sphere.centre * a.views + b.sphere.centre * b.views) / (a.views + b.views);
    a.sphere.radius = std::max(a.sphere.radius, b.sphere.radius);
    a.best_visible = std::max(a.best_visible, b.best_visible);
    a.views += b.views;
    a.missed.insert(a.missed.end(), b.missed.begin(), b.missed.end());
    merged[gone] = true;
  }
  std::vector<FruitletTrack> kept;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (!merged[i]) kept.push_back(tracks_[i]);
  tracks_ = std::move(kept);
}

void FruitletTracker::observe(std::size_t index, double visible) {
  if (index >= tracks_.size()) throw Error("tracker: no track " + std::to_string(index));
  tracks_[index].best_visible = std::max(tracks_[index].best_visible, visible);
}

void FruitletTracker::compare(std::size_t index, const Eigen::Vector3d& eye, double predicted,
                              double observed) {
  if (index >= tracks_.size()) throw Error("tracker: no track " + std::to_string(index));
  if (!(predicted > 0) || !(observed < predicted)) return;
  tracks_[index].missed.push_back({eye, (predicted - std::max(0.0, observed)) / predicted});
}

namespace {
const std::vector<std::string> kFruitletColumns = {"fruitlet",     "x",    "y", "z", "radius_m",
                                                   "best_visible", "views"};
}  // namespace

std::vector<FruitletTrack> readFruitletsCsv(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::read(file, kFruitletColumns);
  std::vector<FruitletTrack> tracks;
  for (std::size_t r = 0; r < table.size(); ++r) {
    FruitletTrack t;
    t.sphere.centre = {table.number(r, "x"), table.number(r, "y"), table.number(r, "z")};
    t.sphere.radius = table.number(r, "radius_m", Range::positive(1));
    t.best_visible = table.number(r, "best_visible", Range::closed(0, 1));
    t.views = table.integer(r, "views", 1, std::numeric_limits<int>::max());
    tracks.push_back(t);
  }
  return tracks;
}

void writeFruitletsCsv(const std::filesystem::path& file,
                       const std::vector<FruitletTrack>& tracks) {
  CsvTable table(kFruitletColumns);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const FruitletTrack& t = tracks[i];
    const Eigen::Vector3d& c = t.sphere.centre;
    table.addRow({std::to_string(i), formatNumber(c.x()), formatNumber(c.y()), formatNumber(c.z()),
                  formatNumber(t.sphere.radius), formatNumber(t.best_visible),
                  std::to_string(t.views)});
  }
  table.write(file);
}

}  // namespace fvp
