// Procedural apple trees: a topology of leaders and laterals built from
// tapered segments, spurs with leaf rosettes along the laterals, leafy shoots,
// fruitlet clusters at some spurs (the target on the robot side, y < 0, with
// neighbours 5-30 cm away) and the AprilTag hanging beside the target. The
// parts are in tree_skeleton.cpp, foliage.cpp, fruitlet_clusters.cpp and
// tag_placement.cpp; this file calls them in the order that fixes what a
// seed draws.
#include <fvp/sim/scene.hpp>

#include "tree_draft.hpp"

namespace fvp::sim {
namespace {

void quantizeAll(Scene& scene) {
  for (Segment& s : scene.segments) {
    s.a = quantize(s.a);
    s.b = quantize(s.b);
    s.radius_a = quantize(s.radius_a);
    s.radius_b = quantize(s.radius_b);
  }
  for (Leaf& l : scene.leaves) {
    l.base = quantize(l.base);
    l.direction = quantize(l.direction);
    l.normal = quantize(l.normal);
    l.length = quantize(l.length);
    l.width = quantize(l.width);
    l.curl = quantize(l.curl);
    l.shade = quantize(l.shade);
  }
  for (Cluster& c : scene.clusters) c.spur = quantize(c.spur);
  for (Fruitlet& f : scene.fruitlets) {
    const Eigen::Quaterniond& q = f.orientation;
    f.orientation =
        Eigen::Quaterniond(quantize(q.w()), quantize(q.x()), quantize(q.y()), quantize(q.z()));
  }
}

}  // namespace

Scene generateScene(Topology topology, Foliage foliage, std::uint64_t seed) {
  Scene scene;
  scene.topology = topology;
  scene.foliage = foliage;
  scene.seed = seed;
  Rng rng(seed);
  TreeDraft tree{scene, rng, {}, {}, {}, false};
  growSkeleton(tree);
  for (const Branch& b : tree.branches)
    if (b.lateral) addSpurs(tree, b);
  placeClusters(tree);
  keepTargetLinesOfSightClear(tree);
  for (Spur& s : tree.spurs)
    if (!s.used) addRosette(tree, s, kStatic);
  for (const Branch& b : tree.branches)
    if (b.lateral) addShootLeaves(tree, b);
  placeTag(tree);
  quantizeAll(scene);
  return scene;
}

}  // namespace fvp::sim
