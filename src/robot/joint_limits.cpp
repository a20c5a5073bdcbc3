#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/robot/joint_limits.hpp>
#include <sstream>

namespace fvp {
namespace {

double positive(const YAML::Node& node, const std::string& key, const std::string& path,
                const std::filesystem::path& file) {
  const double value = required<double>(node, key, file);
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream problem;
    problem << "key '" << path << "." << key << "' must be a positive number (is " << value << ")";
    throw Error(file, problem.str());
  }
  return value;
}

double scaling(const YAML::Node& root, const std::string& key, const std::filesystem::path& file) {
  const double value = optional<double>(root, key, 1.0, file);
  if (!(value > 0.0 && value <= 1.0)) {
    std::ostringstream problem;
    problem << "key '" << key << "' must be in (0, 1] (is " << value << ")";
    throw Error(file, problem.str());
  }
  return value;
}

JointLimit readJoint(const YAML::Node& node, const std::string& name,
                     const std::filesystem::path& file) {
  const std::string path = "joint_limits." + name;
  if (!node.IsMap()) throw Error(file, "key '" + path + "' must be a map");
  JointLimit limit;
  if (optional<bool>(node, "has_velocity_limits", false, file))
    limit.max_velocity = positive(node, "max_velocity", path, file);
  if (!optional<bool>(node, "has_acceleration_limits", false, file))
    throw Error(file, "key '" + path +
                          ".has_acceleration_limits' must be true: trajectories are timed "
                          "with acceleration limits");
  limit.max_acceleration = positive(node, "max_acceleration", path, file);
  return limit;
}

JointLimits fromNode(const YAML::Node& root, const std::filesystem::path& file) {
  if (!root.IsMap()) throw Error(file, "expected a map with key 'joint_limits'");
  const YAML::Node joints = requireKey(root, "joint_limits", file);
  if (!joints.IsMap()) throw Error(file, "key 'joint_limits' must be a map of joints");
  JointLimits limits;
  limits.source = file;
  limits.velocity_scaling = scaling(root, "default_velocity_scaling_factor", file);
  limits.acceleration_scaling = scaling(root, "default_acceleration_scaling_factor", file);
  for (const auto& entry : joints) {
    if (!entry.first.IsScalar())
      throw Error(file, "key 'joint_limits' must map joint names to their limits");
    const std::string name = entry.first.Scalar();
    limits.joints[name] = readJoint(entry.second, name, file);
  }
  return limits;
}

}  // namespace

JointLimits JointLimits::load(const std::filesystem::path& file) {
  return withFile(file, [&] { return fromNode(loadYamlFile(file), file); });
}

JointLimits JointLimits::parse(const std::string& yaml, const std::filesystem::path& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(what, std::string("invalid YAML: ") + e.msg);
  }
  return withFile(what, [&] { return fromNode(root, what); });
}

void JointLimits::applyTo(RobotModel& model) const {
  JointVector velocity = model.velocityLimits();
  JointVector acceleration;
  for (int i = 0; i < kRobotDof; ++i) {
    const std::string& name = model.joints()[static_cast<std::size_t>(i)].name;
    const auto it = joints.find(name);
    if (it == joints.end()) throw Error(source, "missing key 'joint_limits." + name + "'");
    if (it->second.max_velocity) velocity[i] = *it->second.max_velocity;
    velocity[i] *= velocity_scaling;
    acceleration[i] = it->second.max_acceleration * acceleration_scaling;
  }
  model.setVelocityLimits(velocity);
  model.setAccelerationLimits(acceleration);
}

std::filesystem::path jointLimitsBeside(const std::filesystem::path& urdf) {
  return urdf.parent_path() / "joint_limits.yaml";
}

}  // namespace fvp
