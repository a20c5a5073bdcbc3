#include <algorithm>
#include <cmath>
#include <fvp/sim/wind.hpp>

namespace fvp::sim {

Eigen::Vector3d WindModel::sample(Rng& rng) const {
  double magnitude = std::abs(rng.normal(typical_m, spread_m));
  if (rng.uniform() < gust_probability)
    magnitude = rng.uniform(std::min(typical_m + spread_m, max_m), max_m);
  magnitude = std::min(magnitude, max_m);
  Eigen::Vector3d direction = rng.unitVector();
  direction.z() *= vertical_scale;
  return magnitude * direction.normalized();
}

std::vector<Eigen::Vector3d> WindModel::sample(Rng& rng, int clusters) const {
  std::vector<Eigen::Vector3d> offsets;
  offsets.reserve(clusters);
  for (int k = 0; k < clusters; ++k) offsets.push_back(sample(rng));
  return offsets;
}

}  // namespace fvp::sim
