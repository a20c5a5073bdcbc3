#pragma once
// attention.yaml: center {x,y,z}, radius (metres), and the tag pose
// {translation, quaternion} when the region came from a tag.

#include <filesystem>
#include <fvp/core/attention_region.hpp>

namespace fvp {

/// fvp::Error naming the file when a key is missing, not finite or out of range.
AttentionRegion readAttention(const std::filesystem::path& file);
void writeAttention(const std::filesystem::path& file, const AttentionRegion& region);

}  // namespace fvp
