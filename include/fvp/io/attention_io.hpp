#pragma once
// attention.yaml: center {x,y,z}, radius (metres), and the tag pose
// {translation, quaternion} when the region came from a tag.

#include <filesystem>
#include <fvp/core/attention_region.hpp>

namespace fvp {

AttentionRegion readAttention(const std::filesystem::path& file);
void writeAttention(const std::filesystem::path& file, const AttentionRegion& region);

}  // namespace fvp
