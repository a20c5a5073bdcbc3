#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/perception/centroids.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <limits>
#include <map>

namespace fvp {
namespace {

cv::Mat wideLabels(const cv::Mat& mask) {
  if (mask.type() == CV_16UC1) return mask;
  if (mask.type() != CV_8UC1) throw Error("tracker: mask must be CV_16UC1 or CV_8UC1");
  cv::Mat wide;
  mask.convertTo(wide, CV_16U);
  return wide;
}

struct MaskSize {
  int pixels = 0;
  double radius_px = 0;  // a disc of radius R has mean squared distance R^2/2 from its centre
};

std::map<int, MaskSize> maskSizes(const cv::Mat& labels) {
  struct Moments {
    double n = 0, su = 0, sv = 0, s2 = 0;
  };
  std::map<int, Moments> moments;
  for (int v = 0; v < labels.rows; ++v) {
    const std::uint16_t* row = labels.ptr<std::uint16_t>(v);
    for (int u = 0; u < labels.cols; ++u)
      if (row[u]) {
        Moments& m = moments[row[u]];
        m.n += 1, m.su += u, m.sv += v, m.s2 += double(u) * u + double(v) * v;
      }
  }
  std::map<int, MaskSize> sizes;
  for (const auto& [label, m] : moments) {
    const double mu = m.su / m.n, mv = m.sv / m.n;
    sizes[label] = {static_cast<int>(m.n),
                    std::sqrt(std::max(0.0, 2 * (m.s2 / m.n - mu * mu - mv * mv)))};
  }
  return sizes;
}

}  // namespace

std::vector<TrackedDetection> FruitletTracker::addFrame(
    const cv::Mat& disparity, const cv::Mat& mask, const Pose& pose, const StereoCamera& camera,
    const std::optional<AttentionRegion>& attention) {
  mergeOverlapping();
  const cv::Mat labels = wideLabels(mask);
  const std::map<int, MaskSize> sizes = maskSizes(labels);
  const Pose world_to_camera = pose.inverse();
  std::vector<TrackedDetection> detections;
  for (const DetectionCentroid& c :
       detectionCentroids(disparity, labels, pose, camera, attention)) {
    const double depth = (world_to_camera * c.position).z();
    const MaskSize& size = sizes.at(c.detection);
    detections.push_back(
        {c.detection, c.position, size.radius_px * depth / camera.fx(), depth, size.pixels, -1});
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
      tracks_.push_back({{positions[i], radius}, 0.0, 1});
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
