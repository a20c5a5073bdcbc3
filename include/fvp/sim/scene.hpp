#pragma once
// A synthetic orchard scene: one procedural apple tree with fruitlet clusters,
// leaves and a hanging AprilTag, everything needed to re-render it, and its
// ground truth.
//
// World frame (docs/design.md#frames-and-conventions): metres, z up. The trunk stands at the
// origin; the orchard row runs along x. The ROBOT SIDE is y < 0: the target
// cluster sits on the -y face of the canopy, the tag faces -y, and a camera
// looking at the target looks roughly along +y (see frontalView()).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fvp/core/pose.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/perception/palette.hpp>
#include <string>
#include <vector>

namespace fvp::sim {

enum class Topology { Spindle, CentralLeader, BiAxis };
enum class Foliage { Low, Medium, High };

/// "spindle", "central-leader", "bi-axis" / "low", "medium", "high".
std::string toString(Topology topology);
std::string toString(Foliage foliage);
/// Inverse of toString; fvp::Error naming the accepted values otherwise.
Topology parseTopology(const std::string& name);
Foliage parseFoliage(const std::string& name);

// The fruitlet colours are perception's palette (fvp/perception/palette.hpp):
// one definition for what is painted and what is sought.

/// Wind group of a part: kStatic = moves never, k >= 0 = moves rigidly with cluster k.
constexpr int kStatic = -1;

/// A tapered cylinder segment (Embree round linear curve: a cone with round
/// joints). Branches, spur stubs, pedicels and the tag's string.
struct Segment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius_a = 0, radius_b = 0;  // metres
  int group = kStatic;
  bool pedicel = false;  // green stalk instead of bark
};

/// A curved elliptical leaf blade starting at `base`, its midrib along
/// `direction`, its face normal `normal` (both re-orthonormalised when used).
/// The midrib bends toward -normal by curl*length at the tip.
struct Leaf {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double length = 0.06, width = 0.03;  // metres
  double curl = 0.1;                   // fraction of the length
  double shade = 1.0;                  // albedo factor, per-leaf colour variation
  int group = kStatic;
};

/// A fruitlet: an ellipsoid with semi-axes `radii` along the columns of
/// `orientation` (radii.z() the longest, along the pedicel). The caliper
/// diameter is twice the smaller of radii.x(), radii.y().
struct Fruitlet {
  int id = 0;
  int cluster = 0;
  int color = 0;  // index into fruitletPalette()
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d radii = Eigen::Vector3d::Constant(0.005);

  double diameterMm() const { return 2000.0 * std::min(radii.x(), radii.y()); }
  Eigen::Matrix3d axes() const { return orientation.normalized().toRotationMatrix(); }
};

struct Cluster {
  int id = 0;
  Eigen::Vector3d spur = Eigen::Vector3d::Zero();  // where the pedicels meet
  std::vector<int> fruitlets;                      // ids into Scene::fruitlets
  Eigen::Vector3d center(const std::vector<Fruitlet>& all) const;
};

/// The AprilTag: a flat square of (10/8)*size_m (white border included)
/// centred on pose; tag frame x right and y up as seen from the front, z out
/// of the printed face (ground_truth.yaml convention).
struct Tag {
  std::string family = "tag36h11";
  int id = 0;
  double size_m = 0.02795;  // edge of the black square
  Pose pose = Pose::Identity();
};

struct Scene {
  Topology topology = Topology::Spindle;
  Foliage foliage = Foliage::Medium;
  std::uint64_t seed = 0;
  std::vector<Segment> segments;
  std::vector<Leaf> leaves;
  std::vector<Fruitlet> fruitlets;  // fruitlets[i].id == i
  std::vector<Cluster> clusters;    // clusters[k].id == k
  int target_cluster = 0;
  Tag tag;
};

/// A procedural tree of the given topology and foliage. Same seed, same scene.
Scene generateScene(Topology topology, Foliage foliage, std::uint64_t seed);

/// Scene YAML (see writeScene); fvp::Error naming the file on bad content.
Scene readScene(const std::filesystem::path& file);
/// Writes the scene atomically. The text is a function of the scene only
/// (same scene, byte-identical file), and readScene gives back the same
/// numbers (generated scenes hold values rounded to micrometres/microradians).
void writeScene(const std::filesystem::path& file, const Scene& scene);
std::string sceneToYaml(const Scene& scene);

/// The rotation of `pose` as the scene file writes it: w >= 0, components
/// rounded to 1e-9. Generated tag poses are fixed points (their canonical
/// quaternion gives back the same pose), so a scene file reads back exactly.
Eigen::Quaterniond canonicalQuaternion(const Pose& pose);

/// ground_truth.yaml content: the target cluster's fruitlets and the tag.
GroundTruth groundTruth(const Scene& scene);

/// Left-camera pose `distance` in front of the target cluster (on the robot
/// side, y < 0) looking at it along +y, image up = world z.
Pose frontalView(const Scene& scene, double distance = 0.35);

}  // namespace fvp::sim
