#pragma once
// Wind: every cluster, with its pedicels and spur leaves, is displaced
// rigidly per frame by a random offset from its rest position. Typical
// magnitude 3-5 mm, gusts up to 1 cm (the paper's observed point-cloud shifts).

#include <Eigen/Core>
#include <fvp/core/rng.hpp>
#include <vector>

namespace fvp::sim {

struct WindModel {
  double typical_m = 0.004;  // mean offset magnitude
  double spread_m = 0.001;   // its standard deviation
  double gust_probability = 0.1;
  double max_m = 0.010;         // gusts are uniform in (typical + spread, max]; hard cap
  double vertical_scale = 0.5;  // clusters swing more sideways than up/down

  /// One offset (world, metres).
  Eigen::Vector3d sample(Rng& rng) const;
  /// One offset per cluster.
  std::vector<Eigen::Vector3d> sample(Rng& rng, int clusters) const;
};

}  // namespace fvp::sim
