#pragma once
// A viewpoint candidate: a camera pose looking at a target, with its
// information gain, motion cost and utility once scored.

#include <Eigen/Core>
#include <fvp/core/pose.hpp>
#include <fvp/map/information_gain.hpp>
#include <limits>

namespace fvp {

struct Candidate {
  Pose pose = Pose::Identity();  // camera (left optical) to world; +z looks at `target`
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double sensor_distance = 0;  // |eye - target|, metres
  int index = 0;               // order of sampling (ties in the heap go to the lower index)
  // Filled in by scoring (NaN when the variant does not compute them):
  ViewpointGain gain;
  double ig = std::numeric_limits<double>::quiet_NaN();
  double cost = 0;     // Euclidean distance from the current camera position, metres
  double utility = 0;  // IG - alpha * cost (0 for the naive samplers); fvp-whole: gain per second
  // fvp-whole (whole_view_gain.hpp): the whole-view gain and the estimated
  // seconds to reach the view and capture there.
  double whole_gain = std::numeric_limits<double>::quiet_NaN();
  double seconds = std::numeric_limits<double>::quiet_NaN();

  Eigen::Vector3d position() const { return pose.translation(); }
};

}  // namespace fvp
