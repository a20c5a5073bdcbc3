#pragma once
// A short order in which to visit a few viewpoints from where the camera is:
// the open path start -> p[order[0]] -> p[order[1]] -> ... of least total
// length. Exact (every permutation) up to kExactTourPoints points, which
// covers EDS's six; beyond that nearest-neighbour then 2-opt, which is never
// longer than nearest neighbour alone.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace fvp {

inline constexpr std::size_t kExactTourPoints = 8;  // 8! = 40320 orders

/// Length of the open path from `start` through `points` in `order`.
inline double tourLength(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& points,
                         const std::vector<std::size_t>& order) {
  double length = 0;
  Eigen::Vector3d at = start;
  for (const std::size_t i : order) {
    length += (points[i] - at).norm();
    at = points[i];
  }
  return length;
}

namespace detail {

inline std::vector<std::size_t> exactTour(const Eigen::Vector3d& start,
                                          const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::size_t> best = order;
  double best_length = tourLength(start, points, order);
  while (std::next_permutation(order.begin(), order.end())) {
    const double length = tourLength(start, points, order);
    if (length < best_length - 1e-12) {
      best_length = length;
      best = order;
    }
  }
  return best;
}

inline std::vector<std::size_t> nearestNeighbourTour(const Eigen::Vector3d& start,
                                                     const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> order;
  std::vector<bool> used(points.size(), false);
  Eigen::Vector3d at = start;
  for (std::size_t step = 0; step < points.size(); ++step) {
    std::size_t nearest = points.size();
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!used[i] && (nearest == points.size() ||
                       (points[i] - at).squaredNorm() < (points[nearest] - at).squaredNorm()))
        nearest = i;
    used[nearest] = true;
    order.push_back(nearest);
    at = points[nearest];
  }
  return order;
}

/// Reverses segments of the path while that shortens it.
inline void improveByTwoOpt(const Eigen::Vector3d& start,
                            const std::vector<Eigen::Vector3d>& points,
                            std::vector<std::size_t>& order) {
  double length = tourLength(start, points, order);
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t i = 0; i + 1 < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size(); ++j) {
        std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i),
                     order.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        const double candidate = tourLength(start, points, order);
        if (candidate < length - 1e-12) {
          length = candidate;
          improved = true;
        } else {
          std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i),
                       order.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        }
      }
  }
}

}  // namespace detail

/// The visiting order of `points` (indices), starting at `start`.
inline std::vector<std::size_t> shortTour(const Eigen::Vector3d& start,
                                          const std::vector<Eigen::Vector3d>& points) {
  if (points.size() <= kExactTourPoints) return detail::exactTour(start, points);
  std::vector<std::size_t> order = detail::nearestNeighbourTour(start, points);
  detail::improveByTwoOpt(start, points, order);
  return order;
}

}  // namespace fvp
