// Fruitlet clusters: the target on a spur on the robot side at working
// height, 2-4 neighbours beside or behind it, a few more elsewhere, and the
// lines of sight from the target toward the frontal view that no leaf may cross.
#include <fvp/core/error.hpp>
#include <optional>

#include "tree_draft.hpp"

namespace fvp::sim {

using Eigen::Vector3d;

namespace {

// Other clusters' fruitlets keep this far from the target cluster's centre:
// the Attention Region's smallest radius (5 cm) plus its 1 cm margin plus the
// largest fruitlet semi-axis (8.4 mm), so that a sphere holding the target
// alone exists.
constexpr double kTargetClearance = 0.0685;
bool fruitletFits(const TreeDraft& tree, const Fruitlet& f, const std::vector<Fruitlet>& others) {
  const double r = f.radii.maxCoeff();
  if (!tree.scene.clusters.empty() &&
      (f.center - tree.scene.clusters[tree.scene.target_cluster].center(tree.scene.fruitlets))
              .norm() < kTargetClearance)
    return false;
  for (const Fruitlet& o : others)
    if ((o.center - f.center).norm() < r + o.radii.maxCoeff() + 0.0008) return false;
  for (const Fruitlet& o : tree.scene.fruitlets)
    if ((o.center - f.center).norm() < r + o.radii.maxCoeff() + 0.0008) return false;
  for (const Segment& s : tree.scene.segments) {
    if (s.pedicel) continue;
    if (distanceToSegment(f.center, s.a, s.b) < r + std::max(s.radius_a, s.radius_b) + 0.001)
      return false;
  }
  return true;
}

// A cluster of 3-6 fruitlets on pedicels from the spur tip; false when the
// fruitlets do not fit among the branches.
bool addCluster(TreeDraft& tree, Spur& spur) {
  const int id = static_cast<int>(tree.scene.clusters.size());
  const int n = static_cast<int>(tree.rng.integer(3, 6));
  int colors[6] = {0, 1, 2, 3, 4, 5};
  for (int i = 5; i > 0; --i) std::swap(colors[i], colors[tree.rng.integer(0, i)]);
  for (int attempt = 0; attempt < 20; ++attempt) {
    // Fruitlets hang outward and down from the spur.
    const Vector3d axis =
        (0.6 * spur.direction - 0.6 * kUp + 0.4 * tree.rng.unitVector()).normalized();
    std::vector<Fruitlet> fruitlets;
    std::vector<Segment> pedicels;
    const double phi0 = tree.rng.uniform(0, 2 * kPi);
    for (int i = 0; i < n; ++i) {
      bool placed = false;
      for (int tries = 0; tries < 30 && !placed; ++tries) {
        const double polar = i == 0 ? tree.rng.uniform(0.0, 0.3) : tree.rng.uniform(0.45, 1.0);
        const double azimuth =
            phi0 + 2 * kPi * i / std::max(1, n - 1) + tree.rng.uniform(-0.5, 0.5);
        const Vector3d u = cone(axis, polar, azimuth);
        Fruitlet f;
        f.id = static_cast<int>(tree.scene.fruitlets.size() + fruitlets.size());
        f.cluster = id;
        f.color = colors[i];
        const double a = quantize(tree.rng.uniform(0.007, 0.014) / 2);
        f.radii = Vector3d(a, quantize(a * tree.rng.uniform(1.0, 1.04)),
                           quantize(a * tree.rng.uniform(1.06, 1.2)));
        // Long axis near the pedicel direction, random tilt and roll.
        const Vector3d z = cone(u, tree.rng.uniform(0, 0.45), tree.rng.uniform(0, 2 * kPi));
        const Vector3d x = rotate(perpendicular(z), z, tree.rng.uniform(0, 2 * kPi));
        Eigen::Matrix3d R;
        R.col(0) = x;
        R.col(1) = z.cross(x);
        R.col(2) = z;
        f.orientation = Eigen::Quaterniond(R);
        const double pedicel = tree.rng.uniform(0.012, 0.026);
        f.center = quantize(spur.tip + u * (pedicel + f.radii.z()));
        if (!fruitletFits(tree, f, fruitlets)) continue;
        Segment s;
        s.a = spur.tip;
        s.b = f.center - u * (0.7 * f.radii.z());
        s.radius_a = 0.0008;
        s.radius_b = 0.0006;
        s.group = id;
        s.pedicel = true;
        fruitlets.push_back(f);
        pedicels.push_back(s);
        placed = true;
      }
      if (!placed) break;
    }
    if (static_cast<int>(fruitlets.size()) < n) continue;
    Cluster cluster;
    cluster.id = id;
    cluster.spur = spur.tip;
    for (const Fruitlet& f : fruitlets) {
      cluster.fruitlets.push_back(f.id);
      tree.scene.fruitlets.push_back(f);
    }
    tree.scene.segments.insert(tree.scene.segments.end(), pedicels.begin(), pedicels.end());
    tree.scene.clusters.push_back(cluster);
    spur.used = true;
    addRosette(tree, spur, id);
    return true;
  }
  return false;
}

void addSome(TreeDraft& tree, std::vector<int> candidates, int count) {
  for (int i = static_cast<int>(candidates.size()) - 1; i > 0; --i)
    std::swap(candidates[i], candidates[tree.rng.integer(0, i)]);
  int added = 0;
  for (int index : candidates) {
    if (added == count) break;
    Spur& s = tree.spurs[index];
    bool crowded = false;
    for (const Cluster& c : tree.scene.clusters)
      crowded = crowded || (c.spur - s.tip).norm() < 0.06;
    if (!crowded && addCluster(tree, s)) ++added;
  }
}

}  // namespace

// The target on the robot side at working height; 2-4 neighbours 7-28 cm
// from it (cluster centres then lie 5-30 cm apart); a few more elsewhere.
void placeClusters(TreeDraft& tree) {
  std::vector<int> front;
  for (std::size_t i = 0; i < tree.spurs.size(); ++i) {
    const Spur& s = tree.spurs[i];
    if (s.tip.z() > 0.8 && s.tip.z() < 1.7 && s.direction.y() < 0.3) front.push_back(int(i));
  }
  if (front.empty()) throw Error("scene generation: no spur on the robot side");
  // The most exposed third of those spurs, by y.
  std::sort(front.begin(), front.end(),
            [&](int a, int b) { return tree.spurs[a].tip.y() < tree.spurs[b].tip.y(); });
  front.resize(std::max<std::size_t>(1, front.size() / 3));
  std::optional<Vector3d> target;
  for (int attempt = 0; attempt < 20 && !target; ++attempt) {
    Spur& s = tree.spurs[front[tree.rng.integer(0, int(front.size()) - 1)]];
    if (!s.used && addCluster(tree, s)) target = s.tip;
  }
  if (!target) throw Error("scene generation: no room for the target cluster");
  tree.scene.target_cluster = 0;

  std::vector<int> near, far;
  for (std::size_t i = 0; i < tree.spurs.size(); ++i) {
    const double d = (tree.spurs[i].tip - *target).norm();
    if (tree.spurs[i].used) continue;
    // Neighbours beside or behind the target, not between it and the robot.
    const bool beside = tree.spurs[i].tip.y() > target->y() - 0.03;
    if (d > 0.07 && d < 0.28) {
      if (beside) near.push_back(int(i));
    } else if (d >= 0.28) {
      far.push_back(int(i));
    }
  }
  addSome(tree, near, static_cast<int>(tree.rng.integer(2, 4)));
  addSome(tree, far, static_cast<int>(tree.rng.integer(3, 6)));
}

// Lines of sight from some target fruitlets toward the frontal view (see
// frontalView()) that no leaf may cross: all of them with low foliage, two
// thirds with medium, one third (at least one) with high. So the first,
// frontal image always sees part of the target, and dense foliage hides the
// rest partly.
void keepTargetLinesOfSightClear(TreeDraft& tree) {
  const Cluster& target = tree.scene.clusters[tree.scene.target_cluster];
  const int n = static_cast<int>(target.fruitlets.size());
  int clear = n;
  if (tree.scene.foliage == Foliage::Medium) clear = (2 * n + 2) / 3;
  if (tree.scene.foliage == Foliage::High) clear = std::max(1, n / 3);
  std::vector<int> ids = target.fruitlets;
  for (int i = n - 1; i > 0; --i) std::swap(ids[i], ids[tree.rng.integer(0, i)]);
  const Vector3d camera = target.center(tree.scene.fruitlets) - 0.35 * Vector3d::UnitY();
  for (int i = 0; i < clear; ++i) {
    const Fruitlet& f = tree.scene.fruitlets[ids[i]];
    Tube tube;
    tube.a = f.center;
    tube.b = camera + 0.01 * (f.center - camera).normalized();
    tube.radius = f.radii.maxCoeff() + 0.002;
    tree.clear_tubes.push_back(tube);
  }
}

}  // namespace fvp::sim
