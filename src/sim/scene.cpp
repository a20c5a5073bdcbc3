// Scene basics: names, palette, ground truth and the frontal view.
#include <fvp/core/error.hpp>
#include <fvp/sim/scene.hpp>

namespace fvp::sim {

std::string toString(Topology topology) {
  switch (topology) {
    case Topology::Spindle:
      return "spindle";
    case Topology::CentralLeader:
      return "central-leader";
    case Topology::BiAxis:
      return "bi-axis";
  }
  return "?";
}

std::string toString(Foliage foliage) {
  switch (foliage) {
    case Foliage::Low:
      return "low";
    case Foliage::Medium:
      return "medium";
    case Foliage::High:
      return "high";
  }
  return "?";
}

Topology parseTopology(const std::string& name) {
  for (Topology t : {Topology::Spindle, Topology::CentralLeader, Topology::BiAxis})
    if (toString(t) == name) return t;
  throw Error("unknown topology '" + name + "' (spindle, central-leader, bi-axis)");
}

Foliage parseFoliage(const std::string& name) {
  for (Foliage f : {Foliage::Low, Foliage::Medium, Foliage::High})
    if (toString(f) == name) return f;
  throw Error("unknown foliage '" + name + "' (low, medium, high)");
}

Eigen::Vector3d Cluster::center(const std::vector<Fruitlet>& all) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int id : fruitlets) sum += all.at(id).center;
  return fruitlets.empty() ? spur : Eigen::Vector3d(sum / double(fruitlets.size()));
}

GroundTruth groundTruth(const Scene& scene) {
  GroundTruth truth;
  for (int id : scene.clusters.at(scene.target_cluster).fruitlets) {
    const Fruitlet& f = scene.fruitlets.at(id);
    FruitletTruth t;
    t.id = f.id;
    t.center = f.center;
    t.diameter_mm = f.diameterMm();
    t.color = fruitletPalette()[f.color].name;
    truth.fruitlets.push_back(t);
  }
  TagTruth tag;
  tag.family = scene.tag.family;
  tag.id = scene.tag.id;
  tag.size_m = scene.tag.size_m;
  tag.pose = scene.tag.pose;
  truth.tag = tag;
  return truth;
}

Pose frontalView(const Scene& scene, double distance) {
  const Eigen::Vector3d target = scene.clusters.at(scene.target_cluster).center(scene.fruitlets);
  return lookAt(target - distance * Eigen::Vector3d::UnitY(), target, Eigen::Vector3d::UnitZ());
}

}  // namespace fvp::sim
