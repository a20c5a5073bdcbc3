#pragma once
// The Embree side of a scene: one sub-scene of static parts (branches, shoot
// leaves, tag) and one per cluster (fruitlets, pedicels, spur leaves), each
// placed in a top-level scene by an instance whose translation is the
// cluster's wind offset of the current frame.

#include <embree3/rtcore.h>

#include <fvp/sim/scene.hpp>
#include <memory>
#include <vector>

namespace fvp::sim {

enum class PartKind { Bark, Leaf, Fruitlet, Tag };  // Bark: curves, pedicels included

/// Sides of the triangulated cone of a segment, and its triangles: the sides
/// (2 per side) then the cap fan at its far end (1 per side).
constexpr int kSegmentSides = 10;
constexpr unsigned kTrianglesPerSegment = 3 * kSegmentSides;

/// Triangles per leaf blade in the mesh.
constexpr int kLeafSegments = 8;
constexpr unsigned kTrianglesPerLeaf = kLeafSegments * 4;

/// An ellipsoid ready for ray intersection: x in the ellipsoid iff
/// |scale * R^T (x - centre)| <= 1.
struct EllipsoidShape {
  Eigen::Vector3d center;
  Eigen::Matrix3d to_unit;  // diag(1/radii) * R^T
  Eigen::Matrix3d normal;   // R * diag(1/radii^2) * R^T (gradient of the quadric)
  Eigen::Vector3d half_extent;
};

/// What one Embree geometry of a sub-scene holds.
struct GeometryInfo {
  PartKind kind = PartKind::Bark;
  // Index into Scene::segments / leaves / fruitlets of primID / triangles per
  // object (kTrianglesPerSegment, kTrianglesPerLeaf, 1).
  std::vector<int> objects;
  // Fruitlet geometries only; shared so that the user-geometry pointer stays valid.
  std::shared_ptr<const std::vector<EllipsoidShape>> ellipsoids;
  std::vector<bool> pedicel;  // curve geometries: primID is a pedicel
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Moves cluster k by offsets[k] (empty = all at rest) and recommits.
  void setWind(const std::vector<Eigen::Vector3d>& offsets);

  RTCScene top() const { return top_; }
  /// Group of an instance id of the top scene: -1 static, k cluster k.
  int group(unsigned instance) const { return instance_group_.at(instance); }
  const GeometryInfo& info(unsigned instance, unsigned geometry) const {
    return infos_.at(group(instance) + 1).at(geometry);
  }
  const std::vector<Eigen::Vector3d>& wind() const { return wind_; }

 private:
  RTCScene buildPart(int group);
  void addCurves(RTCScene scene, std::vector<GeometryInfo>& infos, int group);
  void addLeaves(RTCScene scene, std::vector<GeometryInfo>& infos, int group);
  void addFruitlets(RTCScene scene, std::vector<GeometryInfo>& infos, int group);
  void addTag(RTCScene scene, std::vector<GeometryInfo>& infos);
  void attach(RTCScene scene, RTCGeometry geometry, std::vector<GeometryInfo>& infos,
              GeometryInfo info);

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  std::vector<RTCScene> parts_;
  std::vector<RTCGeometry> instances_;            // [0] static, [k+1] cluster k
  std::vector<int> instance_group_;               // by instance id
  std::vector<std::vector<GeometryInfo>> infos_;  // by group + 1, then geometry id
  std::vector<Eigen::Vector3d> wind_;
};

}  // namespace fvp::sim
