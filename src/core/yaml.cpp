#include <fvp/core/atomic_write.hpp>
#include <fvp/core/yaml.hpp>
#include <set>

namespace fvp {
namespace fs = std::filesystem;

namespace {

// Throws on the first map that holds a scalar key twice, anywhere in `node`.
// Depth-limited like yaml-cpp's parser, so a hostile file cannot recurse deep.
void rejectDuplicateKeys(const YAML::Node& node, const fs::path& file, int depth = 0) {
  if (depth > 256) throw Error(file, "invalid YAML: nested too deep");
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (entry.first.IsScalar() && !seen.insert(entry.first.Scalar()).second)
        throw Error(file, "duplicate key '" + entry.first.Scalar() + "' (line " +
                              std::to_string(entry.first.Mark().line + 1) + ")");
      rejectDuplicateKeys(entry.second, file, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(item, file, depth + 1);
  }
}

}  // namespace

YAML::Node loadYamlFile(const fs::path& file) {
  const std::string text = readText(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file, "invalid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  rejectDuplicateKeys(root, file);
  return root;
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsMap()) return "<map>";
  if (node.IsSequence()) return "<sequence>";
  return "";
}

double requiredIn(const YAML::Node& node, const std::string& key, const Range& range,
                  const fs::path& file) {
  const double value = required<double>(node, key, file);
  const std::string problem = rangeProblem(value, range);
  if (!problem.empty()) throw Error(file, "key '" + key + "' " + problem);
  return value;
}

double optionalIn(const YAML::Node& node, const std::string& key, double fallback,
                  const Range& range, const fs::path& file) {
  if (!node.IsMap() || !node[key]) return fallback;
  return requiredIn(node, key, range, file);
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
