#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/centroids.hpp>
#include <map>

namespace fvp {

namespace {

int labelAt(const cv::Mat& labels, int row, int col) {
  return labels.depth() == CV_16U ? labels.at<std::uint16_t>(row, col)
                                  : labels.at<std::uint8_t>(row, col);
}

void checkImages(const cv::Mat& disparity, const cv::Mat& labels) {
  if (disparity.type() != CV_32FC1) throw Error("centroids: disparity must be CV_32FC1");
  if (labels.type() != CV_16UC1 && labels.type() != CV_8UC1)
    throw Error("centroids: mask must be CV_16UC1 or CV_8UC1");
  if (disparity.size() != labels.size()) throw Error("centroids: disparity and mask sizes differ");
}

}  // namespace

std::vector<MaskCentroid> maskCentroids(const cv::Mat& disparity, const cv::Mat& labels,
                                        const StereoCamera& camera, const Pose& camera_to_world,
                                        const std::optional<AttentionRegion>& attention) {
  checkImages(disparity, labels);
  struct Sum {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::map<int, Sum> sums;
  for (int row = 0; row < labels.rows; ++row) {
    const float* d_row = disparity.ptr<float>(row);
    for (int col = 0; col < labels.cols; ++col) {
      const int label = labelAt(labels, row, col);
      const double d = d_row[col];
      if (label == 0 || !std::isfinite(d) || d <= 0) continue;
      const Eigen::Vector3d world =
          camera_to_world * camera.unproject(col, row, camera.depthFromDisparity(d));
      if (attention && !attention->contains(world)) continue;
      Sum& sum = sums[label];
      sum.total += world;
      ++sum.count;
    }
  }
  std::vector<MaskCentroid> centroids;
  centroids.reserve(sums.size());
  for (const auto& [label, sum] : sums)
    centroids.push_back({label, sum.total / sum.count, sum.count});
  return centroids;
}

}  // namespace fvp
