// Scene YAML. Written by hand (not through YAML::Emitter) so that bulky parts
// (segments, leaves) are one flow list per line and every number is the
// shortest text that reads back to the same double.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/sim/scene.hpp>
#include <sstream>

namespace fvp::sim {
namespace fs = std::filesystem;
namespace {

std::string num(double value) {
  char buffer[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) {
  return "{x: " + num(v.x()) + ", y: " + num(v.y()) + ", z: " + num(v.z()) + "}";
}

std::string quat(const Eigen::Quaterniond& q) {
  return "{w: " + num(q.w()) + ", x: " + num(q.x()) + ", y: " + num(q.y()) + ", z: " + num(q.z()) +
         "}";
}

}  // namespace

Eigen::Quaterniond canonicalQuaternion(const Pose& pose) {
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() *= -1;
  auto round9 = [](double v) { return std::round(v * 1e9) / 1e9; };
  return Eigen::Quaterniond(round9(q.w()), round9(q.x()), round9(q.y()), round9(q.z()));
}

namespace {

std::string list(std::initializer_list<double> values) {
  std::string text = "[";
  for (double v : values) text += (text.size() > 1 ? ", " : "") + num(v);
  return text + "]";
}

Eigen::Vector3d vectorAt(const YAML::Node& list, int first) {
  return {list[first].as<double>(), list[first + 1].as<double>(), list[first + 2].as<double>()};
}

Eigen::Quaterniond quaternionFrom(const YAML::Node& node, const fs::path& file) {
  return Eigen::Quaterniond(required<double>(node, "w", file), required<double>(node, "x", file),
                            required<double>(node, "y", file), required<double>(node, "z", file));
}

// A flow list of numbers of exactly `size` entries.
YAML::Node numberList(const YAML::Node& node, std::size_t size, const std::string& what,
                      const fs::path& file) {
  if (!node.IsSequence() || node.size() != size)
    throw Error(file, what + " must be a list of " + std::to_string(size) + " numbers");
  return node;
}

Segment readSegment(const YAML::Node& node, const fs::path& file) {
  const YAML::Node v = numberList(node, 10, "segment", file);
  Segment s;
  s.a = vectorAt(v, 0);
  s.radius_a = v[3].as<double>();
  s.b = vectorAt(v, 4);
  s.radius_b = v[7].as<double>();
  s.group = v[8].as<int>();
  s.pedicel = v[9].as<int>() != 0;
  return s;
}

Leaf readLeaf(const YAML::Node& node, const fs::path& file) {
  const YAML::Node v = numberList(node, 14, "leaf", file);
  Leaf leaf;
  leaf.base = vectorAt(v, 0);
  leaf.direction = vectorAt(v, 3);
  leaf.normal = vectorAt(v, 6);
  leaf.length = v[9].as<double>();
  leaf.width = v[10].as<double>();
  leaf.curl = v[11].as<double>();
  leaf.shade = v[12].as<double>();
  leaf.group = v[13].as<int>();
  return leaf;
}

void checkScene(const Scene& scene, const fs::path& file) {
  const int clusters = static_cast<int>(scene.clusters.size());
  if (clusters == 0) throw Error(file, "scene has no clusters");
  if (scene.target_cluster < 0 || scene.target_cluster >= clusters)
    throw Error(file, "target_cluster out of range");
  for (std::size_t i = 0; i < scene.fruitlets.size(); ++i) {
    const Fruitlet& f = scene.fruitlets[i];
    if (f.id != static_cast<int>(i)) throw Error(file, "fruitlet ids must be 0, 1, 2, ...");
    if (f.cluster < 0 || f.cluster >= clusters)
      throw Error(file, "fruitlet " + std::to_string(i) + " has no such cluster");
    if (!(f.radii.minCoeff() > 0)) throw Error(file, "fruitlet radii must be positive");
  }
  for (std::size_t k = 0; k < scene.clusters.size(); ++k)
    for (int id : scene.clusters[k].fruitlets)
      if (id < 0 || id >= static_cast<int>(scene.fruitlets.size()))
        throw Error(file, "cluster " + std::to_string(k) + " lists an unknown fruitlet");
  auto checkGroup = [&](int group) {
    if (group < kStatic || group >= clusters) throw Error(file, "wind group out of range");
  };
  for (const Segment& s : scene.segments) checkGroup(s.group);
  for (const Leaf& l : scene.leaves) checkGroup(l.group);
}

}  // namespace

std::string sceneToYaml(const Scene& scene) {
  std::ostringstream out;
  out << "# fvp synthetic orchard scene. World: metres, z up, trunk at the origin, row along x,\n"
         "# robot side y < 0 (cameras look along +y at the target cluster).\n";
  out << "format: fvp-sim-scene/1\n";
  out << "topology: " << toString(scene.topology) << "\n";
  out << "foliage: " << toString(scene.foliage) << "\n";
  out << "seed: " << scene.seed << "\n";
  out << "target_cluster: " << scene.target_cluster << "\n";
  const Eigen::Quaterniond tq = canonicalQuaternion(scene.tag.pose);
  out << "tag: {family: " << scene.tag.family << ", id: " << scene.tag.id
      << ", size_m: " << num(scene.tag.size_m)
      << ", translation: " << vec(scene.tag.pose.translation()) << ", quaternion: " << quat(tq)
      << "}\n";
  out << "clusters:\n";
  for (const Cluster& c : scene.clusters) {
    out << "  - {id: " << c.id << ", spur: " << vec(c.spur) << ", fruitlets: [";
    for (std::size_t i = 0; i < c.fruitlets.size(); ++i) out << (i ? ", " : "") << c.fruitlets[i];
    out << "]}\n";
  }
  out << "# fruitlets: ellipsoid semi-axes radii (m) along the quaternion's x, y, z axes;\n"
         "# diameter_mm = caliper (minor) diameter, informational.\n";
  out << "fruitlets:\n";
  for (const Fruitlet& f : scene.fruitlets) {
    out << "  - {id: " << f.id << ", cluster: " << f.cluster
        << ", color: " << fruitletPalette()[f.color].name
        << ", diameter_mm: " << num(f.diameterMm()) << ", center: " << vec(f.center)
        << ", quaternion: " << quat(f.orientation)
        << ", radii: " << list({f.radii.x(), f.radii.y(), f.radii.z()}) << "}\n";
  }
  out << "# segments: [ax, ay, az, radius_a, bx, by, bz, radius_b, group, pedicel]\n"
         "# group = wind group (-1 static, k = moves with cluster k)\n";
  out << "segments:\n";
  for (const Segment& s : scene.segments)
    out << "  - "
        << list({s.a.x(), s.a.y(), s.a.z(), s.radius_a, s.b.x(), s.b.y(), s.b.z(), s.radius_b,
                 double(s.group), s.pedicel ? 1.0 : 0.0})
        << "\n";
  out << "# leaves: [base xyz, direction xyz, normal xyz, length, width, curl, shade, group]\n";
  out << "leaves:\n";
  for (const Leaf& l : scene.leaves)
    out << "  - "
        << list({l.base.x(), l.base.y(), l.base.z(), l.direction.x(), l.direction.y(),
                 l.direction.z(), l.normal.x(), l.normal.y(), l.normal.z(), l.length, l.width,
                 l.curl, l.shade, double(l.group)})
        << "\n";
  return out.str();
}

void writeScene(const fs::path& file, const Scene& scene) {
  writeTextAtomic(file, sceneToYaml(scene));
}

Scene readScene(const fs::path& file) {
  const YAML::Node root = loadYamlFile(file);
  Scene scene;
  try {
    if (required<std::string>(root, "format", file) != "fvp-sim-scene/1")
      throw Error(file, "not an fvp-sim-scene/1 file");
    scene.topology = parseTopology(required<std::string>(root, "topology", file));
    scene.foliage = parseFoliage(required<std::string>(root, "foliage", file));
    scene.seed = required<std::uint64_t>(root, "seed", file);
    scene.target_cluster = required<int>(root, "target_cluster", file);
    const YAML::Node tag = requireKey(root, "tag", file);
    scene.tag.family = required<std::string>(tag, "family", file);
    scene.tag.id = required<int>(tag, "id", file);
    scene.tag.size_m = required<double>(tag, "size_m", file);
    scene.tag.pose = poseFromYaml(tag, file);
    for (const YAML::Node& c : requireKey(root, "clusters", file)) {
      Cluster cluster;
      cluster.id = required<int>(c, "id", file);
      cluster.spur = requireVector3(c, "spur", file);
      cluster.fruitlets = required<std::vector<int>>(c, "fruitlets", file);
      scene.clusters.push_back(cluster);
    }
    for (const YAML::Node& f : requireKey(root, "fruitlets", file)) {
      Fruitlet fruitlet;
      fruitlet.id = required<int>(f, "id", file);
      fruitlet.cluster = required<int>(f, "cluster", file);
      const std::string color = required<std::string>(f, "color", file);
      fruitlet.color = paletteIndex(color);
      if (fruitlet.color < 0) throw Error(file, "unknown fruitlet colour '" + color + "'");
      fruitlet.center = requireVector3(f, "center", file);
      fruitlet.orientation = quaternionFrom(requireKey(f, "quaternion", file), file);
      const YAML::Node r = numberList(requireKey(f, "radii", file), 3, "radii", file);
      fruitlet.radii = vectorAt(r, 0);
      scene.fruitlets.push_back(fruitlet);
    }
    for (const YAML::Node& s : requireKey(root, "segments", file))
      scene.segments.push_back(readSegment(s, file));
    for (const YAML::Node& l : requireKey(root, "leaves", file))
      scene.leaves.push_back(readLeaf(l, file));
  } catch (const YAML::Exception& e) {
    throw Error(file, "bad scene: " + e.msg);
  } catch (const Error& e) {
    if (e.path().empty()) throw Error(file, e.problem());
    throw;
  }
  for (std::size_t k = 0; k < scene.clusters.size(); ++k)
    if (scene.clusters[k].id != static_cast<int>(k))
      throw Error(file, "cluster ids must be 0, 1, 2, ...");
  checkScene(scene, file);
  return scene;
}

}  // namespace fvp::sim
