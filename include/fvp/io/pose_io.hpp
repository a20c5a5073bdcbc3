#pragma once
// Pose files: one pose `{translation: {x,y,z}, quaternion: {w,x,y,z}}`, or a
// pose list `poses: [ ... ]` (input of fvp-sim-capture, output of planners).

#include <filesystem>
#include <fvp/core/pose.hpp>
#include <vector>

namespace fvp {

Pose readPose(const std::filesystem::path& file);
void writePose(const std::filesystem::path& file, const Pose& pose);

std::vector<Pose> readPoseList(const std::filesystem::path& file);
void writePoseList(const std::filesystem::path& file, const std::vector<Pose>& poses);

}  // namespace fvp
