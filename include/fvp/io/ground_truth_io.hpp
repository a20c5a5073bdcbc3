#pragma once
// ground_truth.yaml (simulation): the target cluster's fruitlets and the tag.

#include <Eigen/Core>
#include <filesystem>
#include <fvp/core/pose.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

struct FruitletTruth {
  int id = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // world, metres
  double diameter_mm = 0;                            // caliper (minor) diameter
  std::string color;                                 // palette name, e.g. "purple"
};

struct TagTruth {
  std::string family = "tag36h11";
  int id = 0;
  double size_m = 0.02795;
  Pose pose = Pose::Identity();  // tag centre to world, z out of the face
};

struct GroundTruth {
  std::vector<FruitletTruth> fruitlets;
  std::optional<TagTruth> tag;
};

GroundTruth readGroundTruth(const std::filesystem::path& file);
void writeGroundTruth(const std::filesystem::path& file, const GroundTruth& truth);

}  // namespace fvp
