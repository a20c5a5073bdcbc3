// DBSCAN against a brute-force reference implementation of the same
// definition (O(n^2) neighbour lists), on random blobs with noise.
#include <gtest/gtest.h>

#include <fvp/core/rng.hpp>
#include <fvp/perception/dbscan.hpp>
#include <limits>
#include <map>

namespace fvp {
namespace {

struct Reference {
  std::vector<bool> core;
  std::vector<int> component;  // per core point: smallest core index of its component
};

Reference bruteForce(const std::vector<Eigen::Vector3d>& points, double eps, int min_samples) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> neighbours(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((points[i] - points[j]).norm() <= eps) neighbours[i].push_back(j);
  Reference ref;
  ref.core.resize(n);
  for (int i = 0; i < n; ++i) ref.core[i] = static_cast<int>(neighbours[i].size()) >= min_samples;
  ref.component.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!ref.core[i] || ref.component[i] >= 0) continue;
    std::vector<int> stack{i};
    ref.component[i] = i;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      for (int q : neighbours[p])
        if (ref.core[q] && ref.component[q] < 0) {
          ref.component[q] = i;
          stack.push_back(q);
        }
    }
  }
  return ref;
}

std::vector<Eigen::Vector3d> blobs(std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> points;
  for (int blob = 0; blob < 5; ++blob) {
    const Eigen::Vector3d centre(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                                 rng.uniform(0.3, 0.5));
    const double spread = rng.uniform(0.002, 0.006);
    for (int i = 0; i < 300; ++i)
      points.push_back(centre + Eigen::Vector3d(rng.normal(0, spread), rng.normal(0, spread),
                                                rng.normal(0, spread)));
  }
  for (int i = 0; i < 200; ++i)  // sparse noise
    points.emplace_back(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15),
                        rng.uniform(0.25, 0.55));
  return points;
}

TEST(Dbscan, MatchesBruteForceDefinition) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto points = blobs(seed);
    const double eps = 0.004;
    const int min_samples = 12;
    const Reference ref = bruteForce(points, eps, min_samples);
    const std::vector<int> labels = dbscan(points, eps, min_samples);
    ASSERT_EQ(labels.size(), points.size());

    // Core points: same partition into clusters as the reference components.
    std::map<int, int> label_of_component, component_of_label;
    int next_expected_label = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!ref.core[i]) continue;
      ASSERT_NE(labels[i], kDbscanNoise);
      const int comp = ref.component[i];
      if (!label_of_component.count(comp)) {
        // Numbered in order of first core point.
        EXPECT_EQ(labels[i], next_expected_label++);
        label_of_component[comp] = labels[i];
        ASSERT_FALSE(component_of_label.count(labels[i]));
        component_of_label[labels[i]] = comp;
      }
      EXPECT_EQ(labels[i], label_of_component[comp]);
    }
    // Border points: the cluster of the nearest core point within eps; else noise.
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (ref.core[i]) continue;
      double best = std::numeric_limits<double>::infinity();
      int expected = kDbscanNoise;
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double d = (points[i] - points[j]).norm();
        if (ref.core[j] && d <= eps && d < best) {
          best = d;
          expected = label_of_component[ref.component[j]];
        }
      }
      EXPECT_EQ(labels[i], expected) << "point " << i;
    }
    EXPECT_GE(label_of_component.size(), 3u);
  }
}

TEST(Dbscan, DenseCellsAndEdgeCases) {
  EXPECT_TRUE(dbscan({}, 0.01, 5).empty());
  // 30 points all in one tiny cell: one cluster; a far single point: noise.
  std::vector<Eigen::Vector3d> points(30, Eigen::Vector3d(0.1, 0.2, 0.3));
  points.emplace_back(1.0, 1.0, 1.0);
  const auto labels = dbscan(points, 0.01, 20);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(labels[i], 0);
  EXPECT_EQ(labels[30], kDbscanNoise);
  // Points at exactly eps spacing on a line are neighbours (<= eps).
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(0.0, 0.0, 0.01 * i);
  const auto chain = dbscan(line, 0.01 + 1e-12, 3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(chain[i], 0);
  EXPECT_THROW(dbscan(line, 0.0, 3), std::exception);
}

}  // namespace
}  // namespace fvp
