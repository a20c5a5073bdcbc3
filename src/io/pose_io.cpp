#include <fvp/core/yaml.hpp>
#include <fvp/io/pose_io.hpp>

namespace fvp {

Pose readPose(const std::filesystem::path& file) { return poseFromYaml(loadYamlFile(file), file); }

void writePose(const std::filesystem::path& file, const Pose& pose) {
  writeYamlFile(file, poseToYaml(pose));
}

std::vector<Pose> readPoseList(const std::filesystem::path& file) {
  const YAML::Node list = requireKey(loadYamlFile(file), "poses", file);
  if (!list.IsSequence()) throw Error(file, "'poses' must be a list");
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < list.size(); ++i) {
    try {
      poses.push_back(poseFromYaml(list[i], file));
    } catch (const Error& e) {
      throw Error(file, "pose " + std::to_string(i) + ": " + e.problem());
    }
  }
  return poses;
}

void writePoseList(const std::filesystem::path& file, const std::vector<Pose>& poses) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const Pose& pose : poses) list.push_back(poseToYaml(pose));
  YAML::Node root;
  root["poses"] = list;
  writeYamlFile(file, root);
}

}  // namespace fvp
