#pragma once
// attention.yaml: center {x,y,z}, radius (metres), and the tag pose
// {translation, quaternion} when the region came from a tag.

#include <filesystem>
#include <fvp/core/attention_region.hpp>

namespace fvp {

/// Limits of a readable attention.yaml (docs/input-limits.md): a fruitlet
/// cluster is ~0.06 m across and within reach of the robot.
constexpr double kMaxAttentionRadius = 10.0;      // metres
constexpr double kMaxAttentionDistance = 1000.0;  // metres, |centre| per axis

/// fvp::Error naming the file when a key is missing, not finite or out of range.
AttentionRegion readAttention(const std::filesystem::path& file);
void writeAttention(const std::filesystem::path& file, const AttentionRegion& region);

}  // namespace fvp
