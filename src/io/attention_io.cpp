#include <fvp/core/yaml.hpp>
#include <fvp/io/attention_io.hpp>

namespace fvp {

AttentionRegion readAttention(const std::filesystem::path& file) {
  const YAML::Node root = loadYamlFile(file);
  AttentionRegion region;
  region.center = requireVector3(root, "center", file);
  if (!(region.center.cwiseAbs().maxCoeff() <= kMaxAttentionDistance))
    throw Error(file, "center lies farther than " + numberText(kMaxAttentionDistance) +
                          " m from the origin");
  region.radius = requiredIn(root, "radius", Range::positive(kMaxAttentionRadius), file);
  if (root["tag"]) region.tag_pose = poseFromYaml(root["tag"], file);
  return region;
}

void writeAttention(const std::filesystem::path& file, const AttentionRegion& region) {
  YAML::Node root;
  root["center"] = vector3ToYaml(region.center);
  root["radius"] = region.radius;
  if (region.tag_pose) root["tag"] = poseToYaml(*region.tag_pose);
  writeYamlFile(file, root);
}

}  // namespace fvp
