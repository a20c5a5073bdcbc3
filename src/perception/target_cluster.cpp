#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

namespace fvp {
namespace {

// A dense 3D grid of densities over the points' bounding box, padded so that
// every Gaussian's mass (4 sigma) fits.
class DensityGrid {
 public:
  DensityGrid(const std::vector<Eigen::Vector3d>& points, const DensityOptions& options)
      : resolution_(options.resolution) {
    const double pad = 4.0 * options.sigma;
    Eigen::Vector3d lo = points.front(), hi = points.front();
    for (const auto& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    origin_ = lo.array() - pad;
    const Eigen::Vector3d extent = (hi - lo).array() + 2.0 * pad;
    size_ = (extent / resolution_).array().ceil().cast<int>() + 1;
    const double cells = static_cast<double>(size_.x()) * size_.y() * size_.z();
    if (cells > 3.0e7)
      throw Error("density map: fruitlets span too large a volume for the grid resolution");
    values_.assign(static_cast<std::size_t>(cells), 0.0);
    // Impulses smoothed by a Gaussian = the sum of Gaussians centred on the
    // points, evaluated at the cell centres (within 4 sigma of each point).
    const int reach = static_cast<int>(std::ceil(pad / resolution_));
    const double inv_two_var = 1.0 / (2.0 * options.sigma * options.sigma);
    for (const auto& p : points) {
      const Eigen::Vector3i c = cellOf(p);
      for (int x = std::max(c.x() - reach, 0); x <= std::min(c.x() + reach, size_.x() - 1); ++x)
        for (int y = std::max(c.y() - reach, 0); y <= std::min(c.y() + reach, size_.y() - 1); ++y)
          for (int z = std::max(c.z() - reach, 0); z <= std::min(c.z() + reach, size_.z() - 1); ++z)
            at(x, y, z) += std::exp(-(centre(x, y, z) - p).squaredNorm() * inv_two_var);
    }
  }

  /// Cells at least as dense as their 26 neighbours and denser than `floor`.
  std::vector<std::pair<double, Eigen::Vector3d>> maxima(double relative_floor) const {
    const double floor = relative_floor * *std::max_element(values_.begin(), values_.end());
    std::vector<std::pair<double, Eigen::Vector3d>> found;
    for (int x = 0; x < size_.x(); ++x)
      for (int y = 0; y < size_.y(); ++y)
        for (int z = 0; z < size_.z(); ++z)
          if (const double v = at(x, y, z); v > floor && isLocalMaximum(x, y, z, v))
            found.emplace_back(v, centre(x, y, z));
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    return found;
  }

 private:
  bool isLocalMaximum(int x, int y, int z, double v) const {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int nx = x + dx, ny = y + dy, nz = z + dz;
          if (nx < 0 || ny < 0 || nz < 0 || nx >= size_.x() || ny >= size_.y() || nz >= size_.z() ||
              (dx == 0 && dy == 0 && dz == 0))
            continue;
          const double w = at(nx, ny, nz);
          // Ties (plateaus) go to the neighbour earlier in scan order, so a
          // plateau gives one maximum.
          if (w > v || (w == v && std::make_tuple(nx, ny, nz) < std::make_tuple(x, y, z)))
            return false;
        }
    return true;
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return ((p - origin_) / resolution_).array().round().cast<int>();
  }
  Eigen::Vector3d centre(int x, int y, int z) const {
    return origin_ + resolution_ * Eigen::Vector3d(x, y, z);
  }
  double& at(int x, int y, int z) {
    return values_[(static_cast<std::size_t>(x) * size_.y() + y) * size_.z() + z];
  }
  double at(int x, int y, int z) const {
    return values_[(static_cast<std::size_t>(x) * size_.y() + y) * size_.z() + z];
  }

  double resolution_;
  Eigen::Vector3d origin_;
  Eigen::Vector3i size_;
  std::vector<double> values_;
};

int nearestIndex(const std::vector<Eigen::Vector3d>& candidates, const Eigen::Vector3d& p) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (const double d2 = (candidates[i] - p).squaredNorm(); d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  return best;
}

std::string metres(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value << " m";
  return out.str();
}

}  // namespace

DensityClusters densityClusters(const std::vector<Eigen::Vector3d>& points,
                                const DensityOptions& options) {
  options.validate();
  DensityClusters clusters;
  if (points.empty()) return clusters;
  const DensityGrid grid(points, options);
  for (const auto& [peak, centre] : grid.maxima(options.min_relative_peak)) {
    clusters.peaks.push_back(peak);
    clusters.centres.push_back(centre);
  }
  for (const auto& p : points) clusters.assignment.push_back(nearestIndex(clusters.centres, p));
  return clusters;
}

AttentionRegion fitAttentionSphere(const std::vector<Eigen::Vector3d>& cluster,
                                   const std::vector<Eigen::Vector3d>& others,
                                   const SphereOptions& options) {
  options.validate();
  if (cluster.empty()) throw Error("attention sphere: the cluster has no fruitlet");
  AttentionRegion region;
  region.center = std::accumulate(cluster.begin(), cluster.end(), Eigen::Vector3d(0, 0, 0)) /
                  static_cast<double>(cluster.size());
  double reach = 0;  // radius needed to hold every cluster fruitlet
  for (const auto& p : cluster) reach = std::max(reach, (p - region.center).norm());
  reach += options.margin;
  double room = std::numeric_limits<double>::infinity();  // radius that keeps others out
  for (const auto& p : others) room = std::min(room, (p - region.center).norm() - options.margin);
  double radius = options.default_radius;
  if (radius < reach)
    radius = reach;
  else if (radius > room)
    radius = std::max(room, reach);
  region.radius = std::max(radius, options.min_radius);
  return region;
}

TargetResult findTarget(const cv::Mat& left, const cv::Mat& disparity, const cv::Mat& mask,
                        const Pose& camera_pose, const StereoCamera& camera,
                        const TargetOptions& options) {
  options.validate();
  TargetResult result;
  const std::vector<TagDetection> tags = detectTags(left, camera, camera_pose, options.tag);
  const auto tag = std::find_if(tags.begin(), tags.end(), [&](const TagDetection& t) {
    return options.tag_id < 0 || t.id == options.tag_id;
  });
  if (tag == tags.end())
    throw Error("no AprilTag " + options.tag.family +
                (options.tag_id < 0 ? "" : " with id " + std::to_string(options.tag_id)) +
                " found in the image");
  result.tag = *tag;
  const Eigen::Vector3d tag_position = tag->tag_in_world.translation();

  result.fruitlets =
      detectionCentroids(disparity, mask, camera_pose, camera, std::nullopt, options.centroids);
  if (result.fruitlets.empty()) throw Error("no fruitlet with 3D points in the image");
  std::vector<Eigen::Vector3d> positions;
  for (const auto& f : result.fruitlets) positions.push_back(f.position);
  result.clusters = densityClusters(positions, options.density);

  result.target = nearestIndex(result.clusters.centres, tag_position);
  const double distance = (result.clusters.centres[result.target] - tag_position).norm();
  if (distance > options.max_tag_distance)
    throw Error("no fruitlet cluster near the tag: the nearest is " + metres(distance) +
                " away (limit " + metres(options.max_tag_distance) + ")");
  std::vector<Eigen::Vector3d> members, others;
  for (std::size_t i = 0; i < positions.size(); ++i)
    (result.clusters.assignment[i] == result.target ? members : others).push_back(positions[i]);
  result.region = fitAttentionSphere(members, others, options.sphere);
  result.region.tag_pose = tag->tag_in_world;
  return result;
}

AttentionRegion extractAttentionRegion(const cv::Mat& left, const cv::Mat& disparity,
                                       const cv::Mat& mask, const Pose& camera_pose,
                                       const StereoCamera& camera, const TargetOptions& options) {
  return findTarget(left, disparity, mask, camera_pose, camera, options).region;
}

}  // namespace fvp
