#pragma once
// One scan as perception lifts it and the map integrates it: world-frame
// points, a per-point ROI label and the sensor origin the rays start from.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fvp {

struct LabeledCloud {
  std::vector<Eigen::Vector3d> points;  // world frame, metres
  std::vector<std::uint8_t> roi;  // one per point: nonzero = the point is on an ROI (fruitlet)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // sensor (camera centre), world frame
};

}  // namespace fvp
