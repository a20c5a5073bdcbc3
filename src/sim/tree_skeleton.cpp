// The tree's skeleton: the topology's leaders and laterals (spindle,
// central leader with scaffold tiers, bi-axis) as wobbly, tapering polylines,
// turned into the scene's segments.
#include "tree_draft.hpp"

namespace fvp::sim {

using Eigen::Vector3d;

namespace {

// Keeps a grown branch in the tree, and returns a copy: later growth may move
// the tree's branches, so no reference into them is held.
Branch keep(TreeDraft& tree, Branch b) {
  tree.branches.push_back(b);
  return b;
}

// Horizontal direction at azimuth `phi`, squeezed across the row (y) as in
// a fruiting wall, rising by `elevation`.
Vector3d lateralDirection(double phi, double elevation) {
  Vector3d h(std::cos(phi), 0.8 * std::sin(phi), 0);
  return (h.normalized() * std::cos(elevation) + kUp * std::sin(elevation)).normalized();
}

void addLaterals(TreeDraft& tree, const Branch& leader, int count, double from, double to,
                 double length_base, double length_top, double radius) {
  double phi = tree.rng.uniform(0, 2 * kPi);
  for (int i = 0; i < count; ++i) {
    const double u = from + (to - from) * (i + tree.rng.uniform(0.1, 0.9)) / count;
    phi += 2.39996 + tree.rng.uniform(-0.3, 0.3);  // golden-angle spiral
    double r_leader;
    const auto [p, d] = along(leader, u, &r_leader);
    const double len = (length_base + (length_top - length_base) * (u - from) / (to - from)) *
                       tree.rng.uniform(0.8, 1.2);
    const Vector3d dir = lateralDirection(phi, tree.rng.uniform(-0.1, 0.35));
    keep(tree,
         grow(tree.rng, p, dir, len, std::min(radius, 0.7 * r_leader), 0.003, 5, 0.15, 0.06, true));
  }
}

void buildSpindle(TreeDraft& tree) {
  const Branch leader =
      keep(tree, grow(tree.rng, {0, 0, 0}, kUp, 2.6, 0.035, 0.008, 13, 0.04, 0.0, false));
  addLaterals(tree, leader, static_cast<int>(tree.rng.integer(15, 20)), 0.22, 0.9, 0.55, 0.3,
              0.012);
}

// Short fruiting laterals along a scaffold, alternating sides.
void addSecondaries(TreeDraft& tree, const Branch& scaffold) {
  const double len = length(scaffold);
  int side = 1;
  for (double s = 0.15 + tree.rng.uniform(0, 0.05); s < len - 0.08;
       s += tree.rng.uniform(0.14, 0.2)) {
    const auto [p, d] = along(scaffold, s / len);
    const Vector3d sideways = d.cross(kUp).normalized() * side;
    side = -side;
    const Vector3d dir = (0.6 * d + 0.8 * sideways + 0.2 * kUp).normalized();
    keep(tree,
         grow(tree.rng, p, dir, tree.rng.uniform(0.18, 0.32), 0.008, 0.003, 4, 0.15, 0.08, true));
  }
}

void buildCentralLeader(TreeDraft& tree) {
  const Branch leader =
      keep(tree, grow(tree.rng, {0, 0, 0}, kUp, 2.3, 0.045, 0.008, 12, 0.03, 0.0, false));
  const double tiers[3] = {0.32, 0.52, 0.72};
  const double lengths[3] = {0.85, 0.7, 0.5};
  for (int t = 0; t < 3; ++t) {
    const int scaffolds = static_cast<int>(tree.rng.integer(3, 4));
    const double phi0 = tree.rng.uniform(0, 2 * kPi);
    for (int s = 0; s < scaffolds; ++s) {
      const double phi = phi0 + 2 * kPi * s / scaffolds + tree.rng.uniform(-0.3, 0.3);
      const auto [p, d] = along(leader, tiers[t] + tree.rng.uniform(-0.03, 0.03));
      const Vector3d dir = lateralDirection(phi, tree.rng.uniform(0.5, 0.75));
      const Branch scaffold =
          keep(tree, grow(tree.rng, p, dir, lengths[t] * tree.rng.uniform(0.85, 1.15), 0.022, 0.006,
                          6, 0.08, 0.12, true));
      addSecondaries(tree, scaffold);
    }
  }
  addLaterals(tree, leader, static_cast<int>(tree.rng.integer(4, 6)), 0.78, 0.95, 0.3, 0.2, 0.01);
}

void buildBiAxis(TreeDraft& tree) {
  const Branch trunk =
      keep(tree, grow(tree.rng, {0, 0, 0}, kUp, 0.5, 0.04, 0.03, 3, 0.02, 0.0, false));
  for (int side : {-1, 1}) {
    const Vector3d dir(side * 0.2, tree.rng.uniform(-0.03, 0.03), 1.0);
    const Branch leader = keep(tree, grow(tree.rng, trunk.points.back(), dir.normalized(), 1.9,
                                          0.028, 0.007, 10, 0.04, 0.0, false));
    addLaterals(tree, leader, static_cast<int>(tree.rng.integer(10, 13)), 0.08, 0.92, 0.45, 0.25,
                0.01);
  }
}

}  // namespace

Branch grow(Rng& rng, const Vector3d& start, Vector3d dir, double length, double r0, double r1,
            int n, double wobble, double droop, bool lateral) {
  Branch b;
  b.lateral = lateral;
  b.points.push_back(start);
  b.radii.push_back(r0);
  const double step = length / n;
  for (int i = 1; i <= n; ++i) {
    dir = (dir + wobble * rng.unitVector() - droop * kUp).normalized();
    b.points.push_back(b.points.back() + step * dir);
    b.radii.push_back(r0 + (r1 - r0) * double(i) / n);
  }
  return b;
}

// A point and direction at arc fraction u of a branch.
std::pair<Vector3d, Vector3d> along(const Branch& b, double u, double* radius) {
  const int n = static_cast<int>(b.points.size()) - 1;
  const double x = std::clamp(u, 0.0, 1.0) * n;
  const int i = std::min(n - 1, static_cast<int>(x));
  const double f = x - i;
  if (radius) *radius = b.radii[i] + f * (b.radii[i + 1] - b.radii[i]);
  return {b.points[i] + f * (b.points[i + 1] - b.points[i]),
          (b.points[i + 1] - b.points[i]).normalized()};
}

double length(const Branch& b) {
  double sum = 0;
  for (std::size_t i = 1; i < b.points.size(); ++i) sum += (b.points[i] - b.points[i - 1]).norm();
  return sum;
}

void addSegments(TreeDraft& tree, const Branch& b) {
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    Segment s;
    s.a = b.points[i - 1];
    s.b = b.points[i];
    s.radius_a = b.radii[i - 1];
    s.radius_b = b.radii[i];
    tree.scene.segments.push_back(s);
  }
}

void growSkeleton(TreeDraft& tree) {
  switch (tree.scene.topology) {
    case Topology::Spindle:
      buildSpindle(tree);
      break;
    case Topology::CentralLeader:
      buildCentralLeader(tree);
      break;
    case Topology::BiAxis:
      buildBiAxis(tree);
      break;
  }
  for (Branch& b : tree.branches) addSegments(tree, b);
}

}  // namespace fvp::sim
