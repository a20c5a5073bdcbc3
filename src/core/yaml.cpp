#include <fvp/core/atomic_write.hpp>
#include <fvp/core/yaml.hpp>

namespace fvp {
namespace fs = std::filesystem;

YAML::Node loadYamlFile(const fs::path& file) {
  const std::string text = readText(file);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file, "invalid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

void writeYamlFile(const fs::path& file, const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << node;
  writeTextAtomic(file, std::string(out.c_str()) + "\n");
}

YAML::Node requireKey(const YAML::Node& node, const std::string& key, const fs::path& file) {
  if (!node.IsMap() || !node[key]) throw Error(file, "missing key '" + key + "'");
  return node[key];
}

Eigen::Vector3d requireVector3(const YAML::Node& node, const std::string& key,
                               const fs::path& file) {
  const YAML::Node v = requireKey(node, key, file);
  return {required<double>(v, "x", file), required<double>(v, "y", file),
          required<double>(v, "z", file)};
}

YAML::Node vector3ToYaml(const Eigen::Vector3d& v) {
  YAML::Node node;
  node["x"] = v.x();
  node["y"] = v.y();
  node["z"] = v.z();
  return node;
}

Pose poseFromYaml(const YAML::Node& node, const fs::path& file) {
  const Eigen::Vector3d t = requireVector3(node, "translation", file);
  const YAML::Node q = requireKey(node, "quaternion", file);
  const Eigen::Quaterniond rotation(required<double>(q, "w", file), required<double>(q, "x", file),
                                    required<double>(q, "y", file), required<double>(q, "z", file));
  try {
    return makePose(t, rotation, "pose");
  } catch (const Error& e) {
    throw Error(file, e.problem());
  }
}

YAML::Node poseToYaml(const Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  YAML::Node node;
  node["translation"] = vector3ToYaml(pose.translation());
  YAML::Node quaternion;
  quaternion["w"] = q.w();
  quaternion["x"] = q.x();
  quaternion["y"] = q.y();
  quaternion["z"] = q.z();
  node["quaternion"] = quaternion;
  return node;
}

}  // namespace fvp
