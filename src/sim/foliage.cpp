// Foliage: spur stubs along the laterals, leaf rosettes on the spurs, leafy
// shoots, each leaf redrawn until it keeps clear of the fruitlets, of the
// lines of sight kept open and of the tag.
#include <functional>

#include "leaf_shape.hpp"
#include "tree_draft.hpp"

namespace fvp::sim {

using Eigen::Vector3d;

namespace {

struct FoliageParams {
  int rosette_min, rosette_max;  // leaves per spur rosette
  double shoot_spacing;          // metres between shoot leaves
  double shoot_fraction;         // outer fraction of each lateral that is a leafy shoot
  int extra_shoots;              // leafy shoots per lateral besides its tip
};

FoliageParams foliageParams(Foliage foliage) {
  switch (foliage) {
    case Foliage::Low:
      return {2, 4, 0.06, 0.25, 0};
    case Foliage::Medium:
      return {4, 6, 0.035, 0.35, 1};
    case Foliage::High:
      return {6, 8, 0.022, 0.45, 2};
  }
  return {4, 6, 0.035, 0.35, 1};
}

Leaf randomLeaf(TreeDraft& tree, const Vector3d& base, const Vector3d& direction, int group) {
  Leaf leaf;
  leaf.base = base;
  leaf.direction = direction;
  // Faces roughly up, rolled a little around the midrib.
  Vector3d n = kUp - kUp.dot(direction) * direction;
  if (n.norm() < 1e-3) n = perpendicular(direction);
  leaf.normal = rotate(n.normalized(), direction, tree.rng.uniform(-0.6, 0.6));
  leaf.length = tree.rng.uniform(0.04, 0.09);
  leaf.width = leaf.length * tree.rng.uniform(0.4, 0.55);
  leaf.curl = tree.rng.uniform(0.05, 0.25);
  leaf.shade = tree.rng.uniform(0.8, 1.2);
  leaf.group = group;
  return leaf;
}

// Adds the leaf, re-drawing its direction a few times if it would cut a
// fruitlet; dropped when it never clears.
void addClearLeaf(TreeDraft& tree, const std::function<Leaf()>& draw) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Leaf leaf = draw();
    if (leafIsClear(tree, leaf)) {
      tree.scene.leaves.push_back(leaf);
      return;
    }
  }
}

}  // namespace

void addSpurs(TreeDraft& tree, const Branch& b) {
  const double len = length(b);
  for (double s = tree.rng.uniform(0.05, 0.09); s < len * 0.95; s += tree.rng.uniform(0.05, 0.09)) {
    double r;
    const auto [p, d] = along(b, s / len, &r);
    // Stubs point away from the branch, preferably upward and outward.
    const Vector3d out = rotate(perpendicular(d), d, tree.rng.uniform(0, 2 * kPi)) + 0.5 * kUp;
    const Vector3d dir = (out - out.dot(d) * d).normalized();
    Spur spur;
    spur.base = p + r * dir;
    spur.tip = spur.base + tree.rng.uniform(0.008, 0.018) * dir;
    spur.direction = dir;
    tree.spurs.push_back(spur);
    Segment stub;
    stub.a = p;
    stub.b = spur.tip;
    stub.radius_a = 0.0028;
    stub.radius_b = 0.002;
    tree.scene.segments.push_back(stub);
  }
}

// True when the leaf keeps clear of every fruitlet and of the space in
// front of the tag.
bool leafIsClear(const TreeDraft& tree, const Leaf& leaf) {
  const LeafFrame f = leafFrame(leaf);
  for (const Fruitlet& fr : tree.scene.fruitlets) {
    if ((fr.center - leaf.base).norm() > leaf.length + 0.02) continue;
    const Eigen::Matrix3d axes = fr.axes();
    const Vector3d inflated = fr.radii.array() + 0.0015;
    for (double t = 0; t <= 1.0001; t += 0.125)
      for (double s : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        const Vector3d local = axes.transpose() * (leafPoint(leaf, f, t, s) - fr.center);
        if (local.cwiseQuotient(inflated).squaredNorm() < 1.0) return false;
      }
  }
  for (const Tube& tube : tree.clear_tubes) {
    if (distanceToSegment(leaf.base, tube.a, tube.b) > leaf.length + tube.radius) continue;
    for (double t = 0; t <= 1.0001; t += 1.0 / 16)
      for (double s = -1.0; s <= 1.0001; s += 0.25)
        if (distanceToSegment(leafPoint(leaf, f, t, s), tube.a, tube.b) < tube.radius) return false;
  }
  if (tree.tag_placed) {
    const Pose world_to_tag = tree.scene.tag.pose.inverse();
    const double half = 0.5 * 1.25 * tree.scene.tag.size_m + 0.01;
    for (double t = 0; t <= 1.0001; t += 0.125)
      for (double s : {-1.0, 0.0, 1.0}) {
        const Vector3d q = world_to_tag * leafPoint(leaf, f, t, s);
        if (std::abs(q.x()) < half && std::abs(q.y()) < half && q.z() > -0.01 && q.z() < 0.4)
          return false;
      }
  }
  return true;
}

void addRosette(TreeDraft& tree, const Spur& spur, int group) {
  const FoliageParams params = foliageParams(tree.scene.foliage);
  const int count = static_cast<int>(tree.rng.integer(params.rosette_min, params.rosette_max)) +
                    (group == kStatic ? 0 : 1);
  const double phi0 = tree.rng.uniform(0, 2 * kPi);
  for (int i = 0; i < count; ++i) {
    const double phi = phi0 + 2 * kPi * i / count;
    addClearLeaf(tree, [&] {
      const Vector3d dir =
          (cone(spur.direction, tree.rng.uniform(0.7, 1.4), phi + tree.rng.uniform(-0.4, 0.4)) -
           0.3 * kUp)
              .normalized();
      return randomLeaf(tree, spur.tip + 0.003 * dir, dir, group);
    });
  }
}

void addShootLeaves(TreeDraft& tree, const Branch& b) {
  const FoliageParams params = foliageParams(tree.scene.foliage);
  const double len = length(b);
  auto leavesAlong = [&](const Branch& shoot, double from) {
    const double l = length(shoot);
    double phi = tree.rng.uniform(0, 2 * kPi);
    for (double s = from; s < l; s += params.shoot_spacing * tree.rng.uniform(0.8, 1.2)) {
      double r;
      // Not a structured binding: the lambda below captures p and d, which
      // C++17 (and clang) only allows for variables.
      const auto point = along(shoot, s / l, &r);
      const Vector3d p = point.first, d = point.second;
      phi += 2.4;
      const Vector3d radial = rotate(perpendicular(d), d, phi);
      addClearLeaf(tree, [&] {
        const Vector3d dir =
            (std::cos(0.8) * d + std::sin(0.8) * radial - 0.25 * kUp + 0.2 * tree.rng.unitVector())
                .normalized();
        return randomLeaf(tree, p + (r + 0.002) * radial, dir, kStatic);
      });
    }
  };
  leavesAlong(b, len * (1.0 - params.shoot_fraction));
  for (int i = 0; i < params.extra_shoots; ++i) {
    const auto [p, d] = along(b, tree.rng.uniform(0.3, 0.8));
    const Vector3d dir = (d + tree.rng.unitVector() * 0.8 + 0.5 * kUp).normalized();
    const Branch shoot =
        grow(tree.rng, p, dir, tree.rng.uniform(0.12, 0.25), 0.003, 0.0015, 3, 0.2, 0.05, false);
    addSegments(tree, shoot);
    leavesAlong(shoot, 0.03);
  }
}

}  // namespace fvp::sim
