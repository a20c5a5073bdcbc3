#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/planning/fibonacci.hpp>
#include <fvp/planning/sampling.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <numeric>

namespace fvp {
namespace {

constexpr double kTwoPi = 6.283185307179586;

/// `count` distinct indices of [0, n) chosen uniformly, ascending (partial
/// Fisher-Yates on fvp::Rng, so the choice is the same everywhere).
std::vector<std::size_t> chooseSubset(std::size_t n, std::size_t count, Rng& rng) {
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (count >= n) return all;
  for (std::size_t i = 0; i < count; ++i) {
    const auto j = static_cast<std::size_t>(
        rng.integer(static_cast<std::int64_t>(i), static_cast<std::int64_t>(n - 1)));
    std::swap(all[i], all[j]);
  }
  all.resize(count);
  std::sort(all.begin(), all.end());
  return all;
}

void appendCap(const Eigen::Vector3d& target, int points, double distance,
               const Eigen::Vector3d& axis, double half_angle, double phase,
               std::vector<Candidate>& out) {
  for (const Eigen::Vector3d& d : fibonacciCap(points, axis, half_angle, phase))
    out.push_back(makeCandidate(target + distance * d, target, static_cast<int>(out.size())));
}

}  // namespace

Candidate makeCandidate(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int index) {
  Candidate c;
  c.pose = lookAt(eye, target);
  c.target = target;
  c.sensor_distance = (eye - target).norm();
  c.index = index;
  return c;
}

std::vector<Candidate> sampleFibonacciAroundTargets(const std::vector<Eigen::Vector3d>& targets,
                                                    const SamplingConfig& config,
                                                    const Eigen::Vector3d& axis, Rng& rng) {
  std::vector<Candidate> out;
  const auto chosen =
      chooseSubset(targets.size(), static_cast<std::size_t>(std::max(0, config.max_targets)), rng);
  for (std::size_t i : chosen)
    appendCap(targets[i], config.points_per_target, config.sensor_distance, axis,
              config.cap_half_angle, rng.uniform(0.0, kTwoPi), out);
  return out;
}

std::vector<Candidate> sampleAroundRegion(const AttentionRegion& attention,
                                          const SamplingConfig& config, const Eigen::Vector3d& axis,
                                          Rng& rng) {
  std::vector<Candidate> out;
  appendCap(attention.center, config.fallback_points, config.sensor_distance, axis,
            config.cap_half_angle, rng.uniform(0.0, kTwoPi), out);
  return out;
}

std::vector<Candidate> sampleRandomAroundTargets(const std::vector<Eigen::Vector3d>& targets,
                                                 const SamplingConfig& config,
                                                 const Eigen::Vector3d& axis, Rng& rng) {
  std::vector<Candidate> out;
  if (targets.empty()) return out;
  if (!(config.min_distance > 0 && config.max_distance >= config.min_distance))
    throw Error("sampling: need 0 < min_distance <= max_distance");
  for (int i = 0; i < config.random_candidates; ++i) {
    const Eigen::Vector3d& target =
        targets[static_cast<std::size_t>(rng.integer(0, std::int64_t(targets.size()) - 1))];
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Eigen::Vector3d d = capDirection(axis, config.cap_half_angle, u1, u2);
    const double distance = rng.uniform(config.min_distance, config.max_distance);
    out.push_back(makeCandidate(target + distance * d, target, i));
  }
  return out;
}

std::vector<Candidate> sampleRandomOnSphere(const AttentionRegion& attention,
                                            const SamplingConfig& config,
                                            const Eigen::Vector3d& axis, Rng& rng) {
  std::vector<Candidate> out;
  for (int i = 0; i < config.random_candidates; ++i) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Eigen::Vector3d d = capDirection(axis, config.cap_half_angle, u1, u2);
    out.push_back(
        makeCandidate(attention.center + config.sphere_distance * d, attention.center, i));
  }
  return out;
}

std::vector<Candidate> evenSphereViewpoints(const AttentionRegion& attention,
                                            const SamplingConfig& config,
                                            const Eigen::Vector3d& axis) {
  std::vector<Candidate> out;
  appendCap(attention.center, config.sphere_points, config.sphere_distance, axis,
            config.cap_half_angle, 0.0, out);
  return out;
}

std::size_t keepInWorkspace(std::vector<Candidate>& candidates, const WorkspaceTree& workspace) {
  const std::size_t before = candidates.size();
  candidates.erase(
      std::remove_if(candidates.begin(), candidates.end(),
                     [&](const Candidate& c) { return !workspace.contains(c.position()); }),
      candidates.end());
  return before - candidates.size();
}

}  // namespace fvp
