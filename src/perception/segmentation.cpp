#include <array>
#include <cstdint>
#include <deque>
#include <fvp/core/error.hpp>
#include <fvp/perception/dbscan.hpp>
#include <fvp/perception/palette.hpp>
#include <fvp/perception/segmentation.hpp>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "depth_edges.hpp"

namespace fvp {
namespace {

constexpr std::uint8_t kNoColor = 255;
constexpr int kUnlabelled = -1;

struct Pixel {
  int u, v;
};

// The 4-neighbourhood.
constexpr std::array<Pixel, 4> kSteps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

// DBSCAN over the 3D points of one colour's pixels; writes instance ids
// (starting at `next_id`) into `instances` and returns the next free id.
int clusterColor(const std::vector<Pixel>& pixels, const cv::Mat& disparity,
                 const StereoCamera& camera, const SegmentationOptions& options, int next_id,
                 cv::Mat& instances) {
  const double focal_baseline = camera.fx() * camera.baseline();
  std::vector<Eigen::Vector3d> points;
  std::vector<Pixel> clustered;
  for (const Pixel& px : pixels) {
    const float d = disparity.at<float>(px.v, px.u);
    if (!detail::validDisparity(d)) continue;
    const double depth = focal_baseline / d;
    if (detail::onDepthEdge(disparity, px.u, px.v, depth, focal_baseline, options.discontinuity_abs,
                            options.discontinuity_rel))
      continue;
    points.push_back(camera.unproject(px.u, px.v, depth));
    clustered.push_back(px);
  }
  const std::vector<int> labels = dbscan(points, options.dbscan_eps, options.dbscan_min_samples);
  int clusters = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == kDbscanNoise) continue;
    instances.at<int>(clustered[i].v, clustered[i].u) = next_id + labels[i];
    clusters = std::max(clusters, labels[i] + 1);
  }
  return next_id + clusters;
}

// Pixels of a colour region without an instance take the instance of the
// nearest labelled pixel of the same colour, nearest along paths inside the
// region (breadth-first growth), at most `max_steps` steps away, through
// pixels where `passable` is non-zero (all pixels when it is empty).
void growInstances(const cv::Mat& colors, const cv::Mat& passable, int max_steps,
                   cv::Mat& instances) {
  cv::Mat steps(instances.size(), CV_32SC1, cv::Scalar(0));
  std::deque<Pixel> queue;
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u)
      if (instances.at<int>(v, u) != kUnlabelled) queue.push_back({u, v});
  while (!queue.empty()) {
    const Pixel px = queue.front();
    queue.pop_front();
    const int id = instances.at<int>(px.v, px.u);
    const int next_steps = steps.at<int>(px.v, px.u) + 1;
    if (next_steps > max_steps) continue;
    const std::uint8_t color = colors.at<std::uint8_t>(px.v, px.u);
    for (const Pixel& step : kSteps) {
      const int u = px.u + step.u, v = px.v + step.v;
      if (u < 0 || v < 0 || u >= instances.cols || v >= instances.rows) continue;
      if (instances.at<int>(v, u) != kUnlabelled || colors.at<std::uint8_t>(v, u) != color)
        continue;
      if (!passable.empty() && !passable.at<std::uint8_t>(v, u)) continue;
      instances.at<int>(v, u) = id;
      steps.at<int>(v, u) = next_steps;
      queue.push_back({u, v});
    }
  }
}

// The one instance that surrounds each 4-connected component of `components`
// (labels 1..n-1): the only label its outside 4-neighbours carry. kUnlabelled
// when they carry another label, none, or the component touches the border.
std::vector<int> enclosingInstances(const cv::Mat& components, int n, const cv::Mat& instances) {
  constexpr int kOpen = -2;  // no neighbour seen yet
  std::vector<int> enclosing(n, kOpen);
  const auto see = [&](int k, int label) {
    int& e = enclosing[k];
    if (e == kOpen)
      e = label;
    else if (e != label)
      e = kUnlabelled;
  };
  for (int v = 0; v < components.rows; ++v)
    for (int u = 0; u < components.cols; ++u) {
      const int k = components.at<int>(v, u);
      if (k == 0) continue;
      for (const Pixel& step : kSteps) {
        const int x = u + step.u, y = v + step.v;
        if (x < 0 || y < 0 || x >= components.cols || y >= components.rows)
          see(k, kUnlabelled);
        else if (components.at<int>(y, x) != k)
          see(k, instances.at<int>(y, x));
      }
    }
  for (int& e : enclosing)
    if (e == kOpen) e = kUnlabelled;
  return enclosing;
}

// Colour pixels that growth did not reach: a component enclosed by one
// instance (a hole without disparity) joins it; any other component is an
// instance of its own (e.g. a fruitlet closer than the SGBM range, or one
// behind a fruitlet of its colour with no disparity of its own). Returns the
// next free id.
int labelUnreached(const cv::Mat& colors, cv::Mat& instances, int next_id) {
  for (int c = 0; c < static_cast<int>(fruitletPalette().size()); ++c) {
    const cv::Mat unreached = (colors == c) & (instances == kUnlabelled);
    cv::Mat components;
    const int n = cv::connectedComponents(unreached, components, 4, CV_32S);
    if (n <= 1) continue;
    std::vector<int> id = enclosingInstances(components, n, instances);
    for (int k = 1; k < n; ++k)
      if (id[k] == kUnlabelled) id[k] = next_id++;
    for (int v = 0; v < instances.rows; ++v)
      for (int u = 0; u < instances.cols; ++u)
        if (const int k = components.at<int>(v, u); k > 0) instances.at<int>(v, u) = id[k];
  }
  return next_id;
}

// Final CV_16UC1 labels: instances of at least `min_pixels`, renumbered 1..k
// in id order.
cv::Mat relabel(const cv::Mat& instances, int ids, int min_pixels) {
  std::vector<int> area(ids, 0);
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u)
      if (const int id = instances.at<int>(v, u); id >= 0) ++area[id];
  std::vector<int> label(ids, 0);
  int next = 0;
  for (int id = 0; id < ids; ++id)
    if (area[id] >= min_pixels) label[id] = ++next;
  if (next > 65535) throw Error("segmentation: more than 65535 instances");
  cv::Mat mask(instances.size(), CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u)
      if (const int id = instances.at<int>(v, u); id >= 0)
        mask.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(label[id]);
  return mask;
}

}  // namespace

cv::Mat classifyPalette(const cv::Mat& bgr, double hsv_threshold, double value_weight) {
  if (bgr.type() != CV_8UC3) throw Error("segmentation: image must be 8-bit BGR");
  const auto& palette = fruitletPalette();
  std::array<Hsv, 6> reference;
  for (std::size_t i = 0; i < palette.size(); ++i)
    reference[i] = rgbToHsv(palette[i].rgb[0], palette[i].rgb[1], palette[i].rgb[2]);
  cv::Mat colors(bgr.size(), CV_8UC1, cv::Scalar(kNoColor));
  for (int v = 0; v < bgr.rows; ++v) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(v);
    std::uint8_t* out = colors.ptr<std::uint8_t>(v);
    for (int u = 0; u < bgr.cols; ++u) {
      const Hsv hsv = rgbToHsv(row[u][2], row[u][1], row[u][0]);
      double best = hsv_threshold;
      for (std::size_t i = 0; i < reference.size(); ++i) {
        const double d = hsvDistance(hsv, reference[i], value_weight);
        if (d <= best) {
          best = d;
          out[u] = static_cast<std::uint8_t>(i);
        }
      }
    }
  }
  return colors;
}

cv::Mat segmentFruitlets(const cv::Mat& bgr, const cv::Mat& disparity, const StereoCamera& camera,
                         const SegmentationOptions& options) {
  options.validate();
  if (disparity.type() != CV_32FC1 || disparity.size() != bgr.size())
    throw Error("segmentation: disparity must be CV_32FC1 of the image's size");
  const cv::Mat colors = classifyPalette(bgr, options.hsv_threshold, options.value_weight);
  std::array<std::vector<Pixel>, 6> pixels;
  for (int v = 0; v < colors.rows; ++v)
    for (int u = 0; u < colors.cols; ++u)
      if (const std::uint8_t c = colors.at<std::uint8_t>(v, u); c != kNoColor)
        pixels[c].push_back({u, v});

  cv::Mat instances(bgr.size(), CV_32SC1, cv::Scalar(kUnlabelled));
  int ids = 0;
  for (const auto& color_pixels : pixels)
    ids = clusterColor(color_pixels, disparity, camera, options, ids, instances);
  // Depth-edge pixels and DBSCAN noise (which have disparity) join their
  // instance whatever their distance; pixels without disparity only within
  // max_growth_px.
  growInstances(colors, disparity > 0, std::numeric_limits<int>::max(), instances);
  growInstances(colors, cv::Mat(), options.max_growth_px, instances);
  ids = labelUnreached(colors, instances, ids);
  return relabel(instances, ids, options.min_mask_pixels);
}

}  // namespace fvp
