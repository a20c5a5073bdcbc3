// Procedural apple trees: a topology of leaders and laterals built from
// tapered segments, spurs with leaf rosettes along the laterals, leafy shoots,
// fruitlet clusters at some spurs (the target on the robot side, y < 0, with
// neighbours 5-30 cm away) and the AprilTag hanging beside the target.
#include <algorithm>
#include <cmath>
#include <functional>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/sim/scene.hpp>
#include <limits>
#include <optional>

#include "leaf_shape.hpp"

namespace fvp::sim {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
const Vector3d kUp = Vector3d::UnitZ();
// Other clusters' fruitlets keep this far from the target cluster's centre:
// the Attention Region's smallest radius (5 cm) plus its 1 cm margin plus the
// largest fruitlet semi-axis (8.4 mm), so that a sphere holding the target
// alone exists.
constexpr double kTargetClearance = 0.0685;
// Frontal views (frontalView) the tag is kept in sight of: from the nearest
// to the farthest initial distance of a session.
constexpr double kFrontalDistances[] = {0.35, 0.42, 0.52};

// A branch as a polyline with radii, kept while growing the tree.
struct Branch {
  std::vector<Vector3d> points;
  std::vector<double> radii;
  bool lateral = false;  // bears spurs and shoot leaves
};

struct Spur {
  Vector3d base;       // on the branch surface
  Vector3d tip;        // end of the stub: where pedicels and leaves meet
  Vector3d direction;  // stub direction
  bool used = false;
};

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

// Any unit vector perpendicular to `d`.
Vector3d perpendicular(const Vector3d& d) {
  const Vector3d helper = std::abs(d.z()) < 0.9 ? kUp : Vector3d::UnitX();
  return d.cross(helper).normalized();
}

// `d` rotated by `angle` around unit `axis`.
Vector3d rotate(const Vector3d& d, const Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis) * d;
}

// A direction at polar angle `polar` from `axis`, azimuth `azimuth` around it.
Vector3d cone(const Vector3d& axis, double polar, double azimuth) {
  const Vector3d u = perpendicular(axis);
  const Vector3d v = axis.cross(u);
  return (std::cos(polar) * axis +
          std::sin(polar) * (std::cos(azimuth) * u + std::sin(azimuth) * v))
      .normalized();
}

double distanceToSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Round to micrometres (or microradians): the scene file then prints short
// numbers that read back exactly.
double quantize(double v) { return std::round(v * 1e6) / 1e6; }
Vector3d quantize(const Vector3d& v) { return {quantize(v.x()), quantize(v.y()), quantize(v.z())}; }

class TreeBuilder {
 public:
  TreeBuilder(Scene& scene, Rng& rng) : scene_(scene), rng_(rng) {}

  void build() {
    switch (scene_.topology) {
      case Topology::Spindle:
        buildSpindle();
        break;
      case Topology::CentralLeader:
        buildCentralLeader();
        break;
      case Topology::BiAxis:
        buildBiAxis();
        break;
    }
    for (Branch& b : branches_) addSegments(b);
    const FoliageParams params = foliageParams(scene_.foliage);
    for (const Branch& b : branches_)
      if (b.lateral) addSpurs(b);
    placeClusters();
    keepTargetLinesOfSightClear();
    for (Spur& s : spurs_)
      if (!s.used) addRosette(s, params, kStatic);
    for (const Branch& b : branches_)
      if (b.lateral) addShootLeaves(b, params);
    placeTag();
    quantizeAll();
  }

 private:
  // ---- branches -----------------------------------------------------------

  // A wobbly, drooping polyline of `n` segments from `start` along `dir`.
  Branch grow(const Vector3d& start, Vector3d dir, double length, double r0, double r1, int n,
              double wobble, double droop, bool lateral) {
    Branch b;
    b.lateral = lateral;
    b.points.push_back(start);
    b.radii.push_back(r0);
    const double step = length / n;
    for (int i = 1; i <= n; ++i) {
      dir = (dir + wobble * rng_.unitVector() - droop * kUp).normalized();
      b.points.push_back(b.points.back() + step * dir);
      b.radii.push_back(r0 + (r1 - r0) * double(i) / n);
    }
    branches_.push_back(b);
    return b;
  }

  // A point and direction at arc fraction u of a branch.
  static std::pair<Vector3d, Vector3d> along(const Branch& b, double u, double* radius = nullptr) {
    const int n = static_cast<int>(b.points.size()) - 1;
    const double x = std::clamp(u, 0.0, 1.0) * n;
    const int i = std::min(n - 1, static_cast<int>(x));
    const double f = x - i;
    if (radius) *radius = b.radii[i] + f * (b.radii[i + 1] - b.radii[i]);
    return {b.points[i] + f * (b.points[i + 1] - b.points[i]),
            (b.points[i + 1] - b.points[i]).normalized()};
  }

  static double length(const Branch& b) {
    double sum = 0;
    for (std::size_t i = 1; i < b.points.size(); ++i) sum += (b.points[i] - b.points[i - 1]).norm();
    return sum;
  }

  // Horizontal direction at azimuth `phi`, squeezed across the row (y) as in
  // a fruiting wall, rising by `elevation`.
  static Vector3d lateralDirection(double phi, double elevation) {
    Vector3d h(std::cos(phi), 0.8 * std::sin(phi), 0);
    return (h.normalized() * std::cos(elevation) + kUp * std::sin(elevation)).normalized();
  }

  void addLaterals(const Branch& leader, int count, double from, double to, double length_base,
                   double length_top, double radius) {
    double phi = rng_.uniform(0, 2 * kPi);
    for (int i = 0; i < count; ++i) {
      const double u = from + (to - from) * (i + rng_.uniform(0.1, 0.9)) / count;
      phi += 2.39996 + rng_.uniform(-0.3, 0.3);  // golden-angle spiral
      double r_leader;
      const auto [p, d] = along(leader, u, &r_leader);
      const double len = (length_base + (length_top - length_base) * (u - from) / (to - from)) *
                         rng_.uniform(0.8, 1.2);
      const Vector3d dir = lateralDirection(phi, rng_.uniform(-0.1, 0.35));
      grow(p, dir, len, std::min(radius, 0.7 * r_leader), 0.003, 5, 0.15, 0.06, true);
    }
  }

  void buildSpindle() {
    const Branch leader = grow({0, 0, 0}, kUp, 2.6, 0.035, 0.008, 13, 0.04, 0.0, false);
    addLaterals(leader, static_cast<int>(rng_.integer(15, 20)), 0.22, 0.9, 0.55, 0.3, 0.012);
  }

  void buildCentralLeader() {
    const Branch leader = grow({0, 0, 0}, kUp, 2.3, 0.045, 0.008, 12, 0.03, 0.0, false);
    const double tiers[3] = {0.32, 0.52, 0.72};
    const double lengths[3] = {0.85, 0.7, 0.5};
    for (int t = 0; t < 3; ++t) {
      const int scaffolds = static_cast<int>(rng_.integer(3, 4));
      const double phi0 = rng_.uniform(0, 2 * kPi);
      for (int s = 0; s < scaffolds; ++s) {
        const double phi = phi0 + 2 * kPi * s / scaffolds + rng_.uniform(-0.3, 0.3);
        const auto [p, d] = along(leader, tiers[t] + rng_.uniform(-0.03, 0.03));
        const Vector3d dir = lateralDirection(phi, rng_.uniform(0.5, 0.75));
        const Branch scaffold =
            grow(p, dir, lengths[t] * rng_.uniform(0.85, 1.15), 0.022, 0.006, 6, 0.08, 0.12, true);
        addSecondaries(scaffold);
      }
    }
    addLaterals(leader, static_cast<int>(rng_.integer(4, 6)), 0.78, 0.95, 0.3, 0.2, 0.01);
  }

  // Short fruiting laterals along a scaffold, alternating sides.
  void addSecondaries(const Branch& scaffold) {
    const double len = length(scaffold);
    int side = 1;
    for (double s = 0.15 + rng_.uniform(0, 0.05); s < len - 0.08; s += rng_.uniform(0.14, 0.2)) {
      const auto [p, d] = along(scaffold, s / len);
      const Vector3d sideways = d.cross(kUp).normalized() * side;
      side = -side;
      const Vector3d dir = (0.6 * d + 0.8 * sideways + 0.2 * kUp).normalized();
      grow(p, dir, rng_.uniform(0.18, 0.32), 0.008, 0.003, 4, 0.15, 0.08, true);
    }
  }

  void buildBiAxis() {
    const Branch trunk = grow({0, 0, 0}, kUp, 0.5, 0.04, 0.03, 3, 0.02, 0.0, false);
    for (int side : {-1, 1}) {
      const Vector3d dir(side * 0.2, rng_.uniform(-0.03, 0.03), 1.0);
      const Branch leader =
          grow(trunk.points.back(), dir.normalized(), 1.9, 0.028, 0.007, 10, 0.04, 0.0, false);
      addLaterals(leader, static_cast<int>(rng_.integer(10, 13)), 0.08, 0.92, 0.45, 0.25, 0.01);
    }
  }

  void addSegments(const Branch& b) {
    for (std::size_t i = 1; i < b.points.size(); ++i) {
      Segment s;
      s.a = b.points[i - 1];
      s.b = b.points[i];
      s.radius_a = b.radii[i - 1];
      s.radius_b = b.radii[i];
      scene_.segments.push_back(s);
    }
  }

  // ---- spurs, rosettes and shoots -----------------------------------------

  void addSpurs(const Branch& b) {
    const double len = length(b);
    for (double s = rng_.uniform(0.05, 0.09); s < len * 0.95; s += rng_.uniform(0.05, 0.09)) {
      double r;
      const auto [p, d] = along(b, s / len, &r);
      // Stubs point away from the branch, preferably upward and outward.
      const Vector3d out = rotate(perpendicular(d), d, rng_.uniform(0, 2 * kPi)) + 0.5 * kUp;
      const Vector3d dir = (out - out.dot(d) * d).normalized();
      Spur spur;
      spur.base = p + r * dir;
      spur.tip = spur.base + rng_.uniform(0.008, 0.018) * dir;
      spur.direction = dir;
      spurs_.push_back(spur);
      Segment stub;
      stub.a = p;
      stub.b = spur.tip;
      stub.radius_a = 0.0028;
      stub.radius_b = 0.002;
      scene_.segments.push_back(stub);
    }
  }

  Leaf randomLeaf(const Vector3d& base, const Vector3d& direction, int group) {
    Leaf leaf;
    leaf.base = base;
    leaf.direction = direction;
    // Faces roughly up, rolled a little around the midrib.
    Vector3d n = kUp - kUp.dot(direction) * direction;
    if (n.norm() < 1e-3) n = perpendicular(direction);
    leaf.normal = rotate(n.normalized(), direction, rng_.uniform(-0.6, 0.6));
    leaf.length = rng_.uniform(0.04, 0.09);
    leaf.width = leaf.length * rng_.uniform(0.4, 0.55);
    leaf.curl = rng_.uniform(0.05, 0.25);
    leaf.shade = rng_.uniform(0.8, 1.2);
    leaf.group = group;
    return leaf;
  }

  // True when the leaf keeps clear of every fruitlet and of the space in
  // front of the tag.
  bool leafIsClear(const Leaf& leaf) const {
    const LeafFrame f = leafFrame(leaf);
    for (const Fruitlet& fr : scene_.fruitlets) {
      if ((fr.center - leaf.base).norm() > leaf.length + 0.02) continue;
      const Eigen::Matrix3d axes = fr.axes();
      const Vector3d inflated = fr.radii.array() + 0.0015;
      for (double t = 0; t <= 1.0001; t += 0.125)
        for (double s : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
          const Vector3d local = axes.transpose() * (leafPoint(leaf, f, t, s) - fr.center);
          if (local.cwiseQuotient(inflated).squaredNorm() < 1.0) return false;
        }
    }
    for (const Tube& tube : clear_tubes_) {
      if (distanceToSegment(leaf.base, tube.a, tube.b) > leaf.length + tube.radius) continue;
      for (double t = 0; t <= 1.0001; t += 1.0 / 16)
        for (double s = -1.0; s <= 1.0001; s += 0.25)
          if (distanceToSegment(leafPoint(leaf, f, t, s), tube.a, tube.b) < tube.radius)
            return false;
    }
    if (tag_placed_) {
      const Pose world_to_tag = scene_.tag.pose.inverse();
      const double half = 0.5 * 1.25 * scene_.tag.size_m + 0.01;
      for (double t = 0; t <= 1.0001; t += 0.125)
        for (double s : {-1.0, 0.0, 1.0}) {
          const Vector3d q = world_to_tag * leafPoint(leaf, f, t, s);
          if (std::abs(q.x()) < half && std::abs(q.y()) < half && q.z() > -0.01 && q.z() < 0.4)
            return false;
        }
    }
    return true;
  }

  // Adds the leaf, re-drawing its direction a few times if it would cut a
  // fruitlet; dropped when it never clears.
  void addClearLeaf(const std::function<Leaf()>& draw) {
    for (int attempt = 0; attempt < 8; ++attempt) {
      const Leaf leaf = draw();
      if (leafIsClear(leaf)) {
        scene_.leaves.push_back(leaf);
        return;
      }
    }
  }

  void addRosette(const Spur& spur, const FoliageParams& params, int group) {
    const int count = static_cast<int>(rng_.integer(params.rosette_min, params.rosette_max)) +
                      (group == kStatic ? 0 : 1);
    const double phi0 = rng_.uniform(0, 2 * kPi);
    for (int i = 0; i < count; ++i) {
      const double phi = phi0 + 2 * kPi * i / count;
      addClearLeaf([&] {
        const Vector3d dir =
            (cone(spur.direction, rng_.uniform(0.7, 1.4), phi + rng_.uniform(-0.4, 0.4)) -
             0.3 * kUp)
                .normalized();
        return randomLeaf(spur.tip + 0.003 * dir, dir, group);
      });
    }
  }

  void addShootLeaves(const Branch& b, const FoliageParams& params) {
    const double len = length(b);
    auto leavesAlong = [&](const Branch& shoot, double from) {
      const double l = length(shoot);
      double phi = rng_.uniform(0, 2 * kPi);
      for (double s = from; s < l; s += params.shoot_spacing * rng_.uniform(0.8, 1.2)) {
        double r;
        // Not a structured binding: the lambda below captures p and d, which
        // C++17 (and clang) only allows for variables.
        const auto point = along(shoot, s / l, &r);
        const Vector3d p = point.first, d = point.second;
        phi += 2.4;
        const Vector3d radial = rotate(perpendicular(d), d, phi);
        addClearLeaf([&] {
          const Vector3d dir =
              (std::cos(0.8) * d + std::sin(0.8) * radial - 0.25 * kUp + 0.2 * rng_.unitVector())
                  .normalized();
          return randomLeaf(p + (r + 0.002) * radial, dir, kStatic);
        });
      }
    };
    leavesAlong(b, len * (1.0 - params.shoot_fraction));
    for (int i = 0; i < params.extra_shoots; ++i) {
      const auto [p, d] = along(b, rng_.uniform(0.3, 0.8));
      const Vector3d dir = (d + rng_.unitVector() * 0.8 + 0.5 * kUp).normalized();
      const std::size_t before = branches_.size();
      grow(p, dir, rng_.uniform(0.12, 0.25), 0.003, 0.0015, 3, 0.2, 0.05, false);
      const Branch shoot = branches_.back();
      branches_.resize(before);
      addSegments(shoot);
      leavesAlong(shoot, 0.03);
    }
  }

  // ---- clusters -------------------------------------------------------------

  bool fruitletFits(const Fruitlet& f, const std::vector<Fruitlet>& others) const {
    const double r = f.radii.maxCoeff();
    if (!scene_.clusters.empty() &&
        (f.center - scene_.clusters[scene_.target_cluster].center(scene_.fruitlets)).norm() <
            kTargetClearance)
      return false;
    for (const Fruitlet& o : others)
      if ((o.center - f.center).norm() < r + o.radii.maxCoeff() + 0.0008) return false;
    for (const Fruitlet& o : scene_.fruitlets)
      if ((o.center - f.center).norm() < r + o.radii.maxCoeff() + 0.0008) return false;
    for (const Segment& s : scene_.segments) {
      if (s.pedicel) continue;
      if (distanceToSegment(f.center, s.a, s.b) < r + std::max(s.radius_a, s.radius_b) + 0.001)
        return false;
    }
    return true;
  }

  // A cluster of 3-6 fruitlets on pedicels from the spur tip; false when the
  // fruitlets do not fit among the branches.
  bool addCluster(Spur& spur) {
    const int id = static_cast<int>(scene_.clusters.size());
    const int n = static_cast<int>(rng_.integer(3, 6));
    int colors[6] = {0, 1, 2, 3, 4, 5};
    for (int i = 5; i > 0; --i) std::swap(colors[i], colors[rng_.integer(0, i)]);
    for (int attempt = 0; attempt < 20; ++attempt) {
      // Fruitlets hang outward and down from the spur.
      const Vector3d axis =
          (0.6 * spur.direction - 0.6 * kUp + 0.4 * rng_.unitVector()).normalized();
      std::vector<Fruitlet> fruitlets;
      std::vector<Segment> pedicels;
      const double phi0 = rng_.uniform(0, 2 * kPi);
      for (int i = 0; i < n; ++i) {
        bool placed = false;
        for (int tries = 0; tries < 30 && !placed; ++tries) {
          const double polar = i == 0 ? rng_.uniform(0.0, 0.3) : rng_.uniform(0.45, 1.0);
          const double azimuth = phi0 + 2 * kPi * i / std::max(1, n - 1) + rng_.uniform(-0.5, 0.5);
          const Vector3d u = cone(axis, polar, azimuth);
          Fruitlet f;
          f.id = static_cast<int>(scene_.fruitlets.size() + fruitlets.size());
          f.cluster = id;
          f.color = colors[i];
          const double a = quantize(rng_.uniform(0.007, 0.014) / 2);
          f.radii = Vector3d(a, quantize(a * rng_.uniform(1.0, 1.04)),
                             quantize(a * rng_.uniform(1.06, 1.2)));
          // Long axis near the pedicel direction, random tilt and roll.
          const Vector3d z = cone(u, rng_.uniform(0, 0.45), rng_.uniform(0, 2 * kPi));
          const Vector3d x = rotate(perpendicular(z), z, rng_.uniform(0, 2 * kPi));
          Eigen::Matrix3d R;
          R.col(0) = x;
          R.col(1) = z.cross(x);
          R.col(2) = z;
          f.orientation = Eigen::Quaterniond(R);
          const double pedicel = rng_.uniform(0.012, 0.026);
          f.center = quantize(spur.tip + u * (pedicel + f.radii.z()));
          if (!fruitletFits(f, fruitlets)) continue;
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
        scene_.fruitlets.push_back(f);
      }
      scene_.segments.insert(scene_.segments.end(), pedicels.begin(), pedicels.end());
      scene_.clusters.push_back(cluster);
      spur.used = true;
      addRosette(spur, foliageParams(scene_.foliage), id);
      return true;
    }
    return false;
  }

  // The target on the robot side at working height; 2-4 neighbours 7-28 cm
  // from it (cluster centres then lie 5-30 cm apart); a few more elsewhere.
  void placeClusters() {
    std::vector<int> front;
    for (std::size_t i = 0; i < spurs_.size(); ++i) {
      const Spur& s = spurs_[i];
      if (s.tip.z() > 0.8 && s.tip.z() < 1.7 && s.direction.y() < 0.3) front.push_back(int(i));
    }
    if (front.empty()) throw Error("scene generation: no spur on the robot side");
    // The most exposed third of those spurs, by y.
    std::sort(front.begin(), front.end(),
              [&](int a, int b) { return spurs_[a].tip.y() < spurs_[b].tip.y(); });
    front.resize(std::max<std::size_t>(1, front.size() / 3));
    std::optional<Vector3d> target;
    for (int attempt = 0; attempt < 20 && !target; ++attempt) {
      Spur& s = spurs_[front[rng_.integer(0, int(front.size()) - 1)]];
      if (!s.used && addCluster(s)) target = s.tip;
    }
    if (!target) throw Error("scene generation: no room for the target cluster");
    scene_.target_cluster = 0;

    std::vector<int> near, far;
    for (std::size_t i = 0; i < spurs_.size(); ++i) {
      const double d = (spurs_[i].tip - *target).norm();
      if (spurs_[i].used) continue;
      // Neighbours beside or behind the target, not between it and the robot.
      const bool beside = spurs_[i].tip.y() > target->y() - 0.03;
      if (d > 0.07 && d < 0.28) {
        if (beside) near.push_back(int(i));
      } else if (d >= 0.28) {
        far.push_back(int(i));
      }
    }
    addSome(near, static_cast<int>(rng_.integer(2, 4)));
    addSome(far, static_cast<int>(rng_.integer(3, 6)));
  }

  void addSome(std::vector<int> candidates, int count) {
    for (int i = static_cast<int>(candidates.size()) - 1; i > 0; --i)
      std::swap(candidates[i], candidates[rng_.integer(0, i)]);
    int added = 0;
    for (int index : candidates) {
      if (added == count) break;
      Spur& s = spurs_[index];
      bool crowded = false;
      for (const Cluster& c : scene_.clusters) crowded = crowded || (c.spur - s.tip).norm() < 0.06;
      if (!crowded && addCluster(s)) ++added;
    }
  }

  // Lines of sight from some target fruitlets toward the frontal view (see
  // frontalView()) that no leaf may cross: all of them with low foliage, two
  // thirds with medium, one third (at least one) with high. So the first,
  // frontal image always sees part of the target, and dense foliage hides the
  // rest partly.
  void keepTargetLinesOfSightClear() {
    const Cluster& target = scene_.clusters[scene_.target_cluster];
    const int n = static_cast<int>(target.fruitlets.size());
    int clear = n;
    if (scene_.foliage == Foliage::Medium) clear = (2 * n + 2) / 3;
    if (scene_.foliage == Foliage::High) clear = std::max(1, n / 3);
    std::vector<int> ids = target.fruitlets;
    for (int i = n - 1; i > 0; --i) std::swap(ids[i], ids[rng_.integer(0, i)]);
    const Vector3d camera = target.center(scene_.fruitlets) - 0.35 * Vector3d::UnitY();
    for (int i = 0; i < clear; ++i) {
      const Fruitlet& f = scene_.fruitlets[ids[i]];
      Tube tube;
      tube.a = f.center;
      tube.b = camera + 0.01 * (f.center - camera).normalized();
      tube.radius = f.radii.maxCoeff() + 0.002;
      clear_tubes_.push_back(tube);
    }
  }

  // ---- tag ------------------------------------------------------------------

  // The tag hangs on a string beside the target cluster, facing the robot.
  void placeTag() {
    const Cluster& target = scene_.clusters[scene_.target_cluster];
    const Vector3d c = target.center(scene_.fruitlets);
    scene_.tag.id = static_cast<int>(rng_.integer(0, 20));
    const double half = 0.5 * 1.25 * scene_.tag.size_m;
    double best = -std::numeric_limits<double>::infinity();
    Pose best_pose = Pose::Identity();
    for (int attempt = 0; attempt < 40; ++attempt) {
      const double side = attempt % 2 ? 1.0 : -1.0;
      const Vector3d centre = c + Vector3d(side * rng_.uniform(0.04, 0.065),
                                           -rng_.uniform(0.015, 0.03), rng_.uniform(-0.03, 0.02));
      // Face -y, turned a little by the string.
      const Eigen::Matrix3d R =
          (Eigen::AngleAxisd(rng_.uniform(-0.2, 0.2), kUp) *
           Eigen::AngleAxisd(rng_.uniform(-0.1, 0.1), Vector3d::UnitX()))
              .toRotationMatrix() *
          (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // x, up, -y columns
      Pose pose = Pose::Identity();
      pose.linear() = R;
      pose.translation() = centre;
      // Poses that do not mark the target rank below every one that does.
      const bool marks = marksTarget(centre);
      const double clearance = tagClearance(pose, half) - (marks ? 0.0 : 1.0);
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
    scene_.tag.pose = pose;
    tag_placed_ = true;
    // No leaf between the tag and the frontal views, so the first image finds
    // it (a grower hangs the tag where the robot will see it).
    for (double distance : kFrontalDistances) {
      Tube tube;
      tube.a = pose.translation();
      tube.b = c - distance * Vector3d::UnitY();
      tube.radius = std::sqrt(2.0) * half + 0.005;
      clear_tubes_.push_back(tube);
    }
    Segment string;
    string.a = scene_.tag.pose * Vector3d(0, half, -0.0005);
    string.b = string.a + Vector3d(0, 0, 0.12);
    string.radius_a = string.radius_b = 0.0004;
    scene_.segments.push_back(string);
    // Leaves grown before the tag (and the target's spur rosette) must keep
    // clear of it and of the lines of sight too.
    std::vector<Leaf> kept;
    for (const Leaf& leaf : scene_.leaves)
      if (leafIsClear(leaf)) kept.push_back(leaf);
    scene_.leaves = kept;
  }

  // Whether a tag at `centre` is nearer the target cluster's centre than any
  // other cluster's, by a margin: target extraction picks the cluster nearest
  // the tag, so the tag must mark the target unambiguously.
  bool marksTarget(const Vector3d& centre) const {
    constexpr double kMargin = 0.02;
    const Cluster& target = scene_.clusters[scene_.target_cluster];
    const double to_target = (target.center(scene_.fruitlets) - centre).norm();
    for (const Cluster& c : scene_.clusters)
      if (c.id != target.id && (c.center(scene_.fruitlets) - centre).norm() < to_target + kMargin)
        return false;
    return true;
  }

  // Smallest gap between the tag (and the space in front of it) and any
  // fruitlet or branch; negative when something is in the way.
  double tagClearance(const Pose& pose, double half) const {
    const Pose inverse = pose.inverse();
    double gap = 1.0;
    auto consider = [&](const Vector3d& p, double radius) {
      const Vector3d q = inverse * p;
      const double dx = std::abs(q.x()) - half, dy = std::abs(q.y()) - half;
      if (q.z() < -0.02 || q.z() > 0.3) return;
      gap = std::min(gap, std::max(dx, dy) - radius);
    };
    for (const Fruitlet& f : scene_.fruitlets) consider(f.center, f.radii.maxCoeff());
    for (const Segment& s : scene_.segments)
      for (double t = 0; t <= 1.0; t += 0.1)
        consider(s.a + t * (s.b - s.a), std::max(s.radius_a, s.radius_b));
    return gap;
  }

  void quantizeAll() {
    for (Segment& s : scene_.segments) {
      s.a = quantize(s.a);
      s.b = quantize(s.b);
      s.radius_a = quantize(s.radius_a);
      s.radius_b = quantize(s.radius_b);
    }
    for (Leaf& l : scene_.leaves) {
      l.base = quantize(l.base);
      l.direction = quantize(l.direction);
      l.normal = quantize(l.normal);
      l.length = quantize(l.length);
      l.width = quantize(l.width);
      l.curl = quantize(l.curl);
      l.shade = quantize(l.shade);
    }
    for (Cluster& c : scene_.clusters) c.spur = quantize(c.spur);
    for (Fruitlet& f : scene_.fruitlets) {
      const Eigen::Quaterniond& q = f.orientation;
      f.orientation =
          Eigen::Quaterniond(quantize(q.w()), quantize(q.x()), quantize(q.y()), quantize(q.z()));
    }
  }

  Scene& scene_;
  Rng& rng_;
  std::vector<Branch> branches_;
  std::vector<Spur> spurs_;
  bool tag_placed_ = false;
  struct Tube {
    Vector3d a, b;
    double radius;
  };
  std::vector<Tube> clear_tubes_;
};

}  // namespace

Scene generateScene(Topology topology, Foliage foliage, std::uint64_t seed) {
  Scene scene;
  scene.topology = topology;
  scene.foliage = foliage;
  scene.seed = seed;
  Rng rng(seed);
  TreeBuilder(scene, rng).build();
  return scene;
}

}  // namespace fvp::sim
