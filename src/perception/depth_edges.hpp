#pragma once
// Internal: depth-edge test shared by point clouds, segmentation and centroids.

#include <cmath>
#include <opencv2/core.hpp>

namespace fvp::detail {

inline bool validDisparity(float d) { return std::isfinite(d) && d > 0.0f; }

/// True when a valid 8-neighbour of (u, v) in `disparity` (CV_32FC1) has a
/// depth farther from `depth` than `jump_abs + jump_rel * depth`; never true
/// when jump_abs < 0 (the test is off).
inline bool onDepthEdge(const cv::Mat& disparity, int u, int v, double depth, double focal_baseline,
                        double jump_abs, double jump_rel) {
  if (jump_abs < 0) return false;
  const double allowed = jump_abs + jump_rel * depth;
  for (int dv = -1; dv <= 1; ++dv) {
    const int y = v + dv;
    if (y < 0 || y >= disparity.rows) continue;
    const float* row = disparity.ptr<float>(y);
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du;
      if ((du == 0 && dv == 0) || x < 0 || x >= disparity.cols) continue;
      if (!validDisparity(row[x])) continue;
      if (std::abs(focal_baseline / row[x] - depth) > allowed) return true;
    }
  }
  return false;
}

}  // namespace fvp::detail
