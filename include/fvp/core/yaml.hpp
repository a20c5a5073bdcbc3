#pragma once
// YAML helpers shared by every file format and config: loading with errors
// that name the file, required keys, and the vector/pose layouts of
// docs/design.md#frames-and-conventions.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>
#include <string>
#include <type_traits>

namespace fvp {

/// Parses a YAML file; fvp::Error "<file>: no such file" / "<file>: invalid YAML: ..."
/// / "<file>: duplicate key ..." (yaml-cpp keeps both, and lookups see the first).
YAML::Node loadYamlFile(const std::filesystem::path& file);
/// Atomically writes `node` (block style) to `file`.
void writeYamlFile(const std::filesystem::path& file, const YAML::Node& node);

/// A node's text for a message: the scalar, or "<map>"/"<sequence>".
std::string scalarText(const YAML::Node& node);

/// node[key], which must exist: fvp::Error "<file>: missing key '<key>'" otherwise.
YAML::Node requireKey(const YAML::Node& node, const std::string& key,
                      const std::filesystem::path& file);

/// node[key] converted to T: fvp::Error naming the file and key when missing
/// or of the wrong type. Floating-point values must be finite, integers must
/// fit T (yaml-cpp refuses overflow).
template <typename T>
T required(const YAML::Node& node, const std::string& key, const std::filesystem::path& file) {
  const YAML::Node value = requireKey(node, key, file);
  T result;
  try {
    result = value.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(file, "key '" + key + "' has the wrong type: '" + scalarText(value) + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(result))
      throw Error(file, "key '" + key + "' is not a finite number: '" + scalarText(value) + "'");
  }
  return result;
}

/// node[key] as a finite number in `range`: fvp::Error naming file, key and value.
double requiredIn(const YAML::Node& node, const std::string& key, const Range& range,
                  const std::filesystem::path& file);
/// The same, or `fallback` when the key is absent.
double optionalIn(const YAML::Node& node, const std::string& key, double fallback,
                  const Range& range, const std::filesystem::path& file);

/// node[key] converted to T, or `fallback` when the key is absent.
template <typename T>
T optional(const YAML::Node& node, const std::string& key, const T& fallback,
           const std::filesystem::path& file) {
  if (!node.IsMap() || !node[key]) return fallback;
  return required<T>(node, key, file);
}

/// {x, y, z} under `key`.
Eigen::Vector3d requireVector3(const YAML::Node& node, const std::string& key,
                               const std::filesystem::path& file);
YAML::Node vector3ToYaml(const Eigen::Vector3d& v);

/// {translation: {x,y,z}, quaternion: {w,x,y,z}}; the quaternion is checked
/// and normalised as in makePose.
Pose poseFromYaml(const YAML::Node& node, const std::filesystem::path& file);
YAML::Node poseToYaml(const Pose& pose);

}  // namespace fvp
