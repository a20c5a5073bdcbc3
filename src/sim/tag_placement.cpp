// The AprilTag: hung on a string beside the target cluster, facing the
// robot, nearer the target than any other cluster, with its lines of sight to
// the frontal views kept clear of leaves.
#include <limits>

#include "tree_draft.hpp"

namespace fvp::sim {

using Eigen::Vector3d;

namespace {

// Frontal views (frontalView) the tag is kept in sight of: from the nearest
// to the farthest initial distance of a session.
constexpr double kFrontalDistances[] = {0.35, 0.42, 0.52};

// Whether a tag at `centre` is nearer the target cluster's centre than any
// other cluster's, by a margin: target extraction picks the cluster nearest
// the tag, so the tag must mark the target unambiguously.
bool marksTarget(const TreeDraft& tree, const Vector3d& centre) {
  constexpr double kMargin = 0.02;
  const Cluster& target = tree.scene.clusters[tree.scene.target_cluster];
  const double to_target = (target.center(tree.scene.fruitlets) - centre).norm();
  for (const Cluster& c : tree.scene.clusters)
    if (c.id != target.id && (c.center(tree.scene.fruitlets) - centre).norm() < to_target + kMargin)
      return false;
  return true;
}

// Smallest gap between the tag (and the space in front of it) and any
// fruitlet or branch; negative when something is in the way.
double tagClearance(const TreeDraft& tree, const Pose& pose, double half) {
  const Pose inverse = pose.inverse();
  double gap = 1.0;
  auto consider = [&](const Vector3d& p, double radius) {
    const Vector3d q = inverse * p;
    const double dx = std::abs(q.x()) - half, dy = std::abs(q.y()) - half;
    if (q.z() < -0.02 || q.z() > 0.3) return;
    gap = std::min(gap, std::max(dx, dy) - radius);
  };
  for (const Fruitlet& f : tree.scene.fruitlets) consider(f.center, f.radii.maxCoeff());
  for (const Segment& s : tree.scene.segments)
    for (double t = 0; t <= 1.0; t += 0.1)
      consider(s.a + t * (s.b - s.a), std::max(s.radius_a, s.radius_b));
  return gap;
}

}  // namespace

// The tag hangs on a string beside the target cluster, facing the robot.
void placeTag(TreeDraft& tree) {
  const Cluster& target = tree.scene.clusters[tree.scene.target_cluster];
  const Vector3d c = target.center(tree.scene.fruitlets);
  tree.scene.tag.id = static_cast<int>(tree.rng.integer(0, 20));
  const double half = 0.5 * 1.25 * tree.scene.tag.size_m;
  double best = -std::numeric_limits<double>::infinity();
  Pose best_pose = Pose::Identity();
  for (int attempt = 0; attempt < 40; ++attempt) {
    const double side = attempt % 2 ? 1.0 : -1.0;
    const Vector3d centre =
        c + Vector3d(side * tree.rng.uniform(0.04, 0.065), -tree.rng.uniform(0.015, 0.03),
                     tree.rng.uniform(-0.03, 0.02));
    // Face -y, turned a little by the string.
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(tree.rng.uniform(-0.2, 0.2), kUp) *
         Eigen::AngleAxisd(tree.rng.uniform(-0.1, 0.1), Vector3d::UnitX()))
            .toRotationMatrix() *
        (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // x, up, -y columns
    Pose pose = Pose::Identity();
    pose.linear() = R;
    pose.translation() = centre;
    // Poses that do not mark the target rank below every one that does.
    const bool marks = marksTarget(tree, centre);
    const double clearance = tagClearance(tree, pose, half) - (marks ? 0.0 : 1.0);
    if (clearance > best) {
      best = clearance;
      best_pose = pose;
    }
    if (marks && clearance > 0.01) break;
  }
  // A pose whose file form (canonical quaternion) reads back to itself.
  Pose pose = best_pose;
  pose.translation() = quantize(best_pose.translation());
  for (int i = 0; i < 10; ++i) {
    const Eigen::Quaterniond q = canonicalQuaternion(pose);
    pose = makePose(pose.translation(), q);
    if (canonicalQuaternion(pose).coeffs() == q.coeffs()) break;
  }
  tree.scene.tag.pose = pose;
  tree.tag_placed = true;
  // No leaf between the tag and the frontal views, so the first image finds
  // it (a grower hangs the tag where the robot will see it).
  for (double distance : kFrontalDistances) {
    Tube tube;
    tube.a = pose.translation();
    tube.b = c - distance * Vector3d::UnitY();
    tube.radius = std::sqrt(2.0) * half + 0.005;
    tree.clear_tubes.push_back(tube);
  }
  Segment string;
  string.a = tree.scene.tag.pose * Vector3d(0, half, -0.0005);
  string.b = string.a + Vector3d(0, 0, 0.12);
  string.radius_a = string.radius_b = 0.0004;
  tree.scene.segments.push_back(string);
  // Leaves grown before the tag (and the target's spur rosette) must keep
  // clear of it and of the lines of sight too.
  std::vector<Leaf> kept;
  for (const Leaf& leaf : tree.scene.leaves)
    if (leafIsClear(tree, leaf)) kept.push_back(leaf);
  tree.scene.leaves = kept;
}

}  // namespace fvp::sim
