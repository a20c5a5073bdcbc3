#include <fvp/core/yaml.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <set>

namespace fvp {

GroundTruth readGroundTruth(const std::filesystem::path& file) {
  const YAML::Node root = loadYamlFile(file);
  const YAML::Node fruitlets = requireKey(root, "fruitlets", file);
  if (!fruitlets.IsSequence()) throw Error(file, "'fruitlets' must be a list");
  GroundTruth truth;
  std::set<int> ids;
  for (const YAML::Node& node : fruitlets) {
    FruitletTruth f;
    f.id = required<int>(node, "id", file);
    f.center = requireVector3(node, "center", file);
    // A fruitlet is millimetres to centimetres across; 1000 mm is beyond any.
    f.diameter_mm = requiredIn(node, "diameter_mm", Range::positive(1000), file);
    if (!ids.insert(f.id).second)
      throw Error(file, "fruitlet id " + std::to_string(f.id) + " appears twice");
    f.color = optional<std::string>(node, "color", "", file);
    truth.fruitlets.push_back(f);
  }
  if (root["tag"]) {
    const YAML::Node node = root["tag"];
    TagTruth tag;
    tag.family = optional<std::string>(node, "family", tag.family, file);
    tag.id = required<int>(node, "id", file);
    tag.size_m = requiredIn(node, "size_m", Range::positive(10), file);
    tag.pose = poseFromYaml(node, file);
    truth.tag = tag;
  }
  return truth;
}

void writeGroundTruth(const std::filesystem::path& file, const GroundTruth& truth) {
  YAML::Node root;
  YAML::Node fruitlets(YAML::NodeType::Sequence);
  for (const FruitletTruth& f : truth.fruitlets) {
    YAML::Node node;
    node["id"] = f.id;
    node["center"] = vector3ToYaml(f.center);
    node["diameter_mm"] = f.diameter_mm;
    node["color"] = f.color;
    fruitlets.push_back(node);
  }
  root["fruitlets"] = fruitlets;
  if (truth.tag) {
    YAML::Node node = poseToYaml(truth.tag->pose);
    node["family"] = truth.tag->family;
    node["id"] = truth.tag->id;
    node["size_m"] = truth.tag->size_m;
    root["tag"] = node;
  }
  writeYamlFile(file, root);
}

}  // namespace fvp
