#pragma once
// The scene generator's working state, shared by its parts: the skeleton
// (tree_skeleton.cpp), the foliage (foliage.cpp), the fruitlet clusters
// (fruitlet_clusters.cpp) and the tag (tag_placement.cpp). Each part draws
// from the one Rng in the order scene_generate.cpp calls them, so a seed
// gives the same scene.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/sim/scene.hpp>
#include <utility>
#include <vector>

namespace fvp::sim {

constexpr double kPi = 3.14159265358979323846;
inline const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// A branch as a polyline with radii, kept while growing the tree.
struct Branch {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  bool lateral = false;  // bears spurs and shoot leaves
};

struct Spur {
  Eigen::Vector3d base;       // on the branch surface
  Eigen::Vector3d tip;        // end of the stub: where pedicels and leaves meet
  Eigen::Vector3d direction;  // stub direction
  bool used = false;
};

// A capsule no leaf may cross: a line of sight to keep open.
struct Tube {
  Eigen::Vector3d a, b;
  double radius;
};

struct TreeDraft {
  Scene& scene;
  Rng& rng;
  std::vector<Branch> branches;
  std::vector<Spur> spurs;
  std::vector<Tube> clear_tubes;
  bool tag_placed = false;
};

// ---- geometry -------------------------------------------------------------

// Any unit vector perpendicular to `d`.
inline Eigen::Vector3d perpendicular(const Eigen::Vector3d& d) {
  const Eigen::Vector3d helper = std::abs(d.z()) < 0.9 ? kUp : Eigen::Vector3d::UnitX();
  return d.cross(helper).normalized();
}

// `d` rotated by `angle` around unit `axis`.
inline Eigen::Vector3d rotate(const Eigen::Vector3d& d, const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis) * d;
}

// A direction at polar angle `polar` from `axis`, azimuth `azimuth` around it.
inline Eigen::Vector3d cone(const Eigen::Vector3d& axis, double polar, double azimuth) {
  const Eigen::Vector3d u = perpendicular(axis);
  const Eigen::Vector3d v = axis.cross(u);
  return (std::cos(polar) * axis +
          std::sin(polar) * (std::cos(azimuth) * u + std::sin(azimuth) * v))
      .normalized();
}

inline double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Round to micrometres (or microradians): the scene file then prints short
// numbers that read back exactly.
inline double quantize(double v) { return std::round(v * 1e6) / 1e6; }
inline Eigen::Vector3d quantize(const Eigen::Vector3d& v) {
  return {quantize(v.x()), quantize(v.y()), quantize(v.z())};
}

// ---- the parts --------------------------------------------------------------

// tree_skeleton.cpp: the topology's leaders and laterals, as segments.
void growSkeleton(TreeDraft& tree);
// A wobbly, drooping polyline of `n` segments from `start` along `dir`.
Branch grow(Rng& rng, const Eigen::Vector3d& start, Eigen::Vector3d dir, double length, double r0,
            double r1, int n, double wobble, double droop, bool lateral);
void addSegments(TreeDraft& tree, const Branch& b);
// A point and direction at arc fraction u of a branch.
std::pair<Eigen::Vector3d, Eigen::Vector3d> along(const Branch& b, double u,
                                                  double* radius = nullptr);
double length(const Branch& b);

// foliage.cpp: spurs along the laterals, their leaf rosettes, leafy shoots.
void addSpurs(TreeDraft& tree, const Branch& b);
void addRosette(TreeDraft& tree, const Spur& spur, int group);
void addShootLeaves(TreeDraft& tree, const Branch& b);
// True when the leaf keeps clear of every fruitlet, of d.clear_tubes and of
// the space in front of the tag.
bool leafIsClear(const TreeDraft& tree, const Leaf& leaf);

// fruitlet_clusters.cpp: the target and the other clusters on free spurs.
void placeClusters(TreeDraft& tree);
void keepTargetLinesOfSightClear(TreeDraft& tree);

// tag_placement.cpp: the tag beside the target, and its lines of sight.
void placeTag(TreeDraft& tree);

}  // namespace fvp::sim
