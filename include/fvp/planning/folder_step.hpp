#pragma once
// A session driven by a robot through files (fvp-step), one step per call.
// The robot writes each frame into a capture folder (images, or disparities
// and masks from its own detector, and the pose); each call integrates the
// one new frame, plans the next move and writes CAPTURE/next.yaml:
//
//   status: move
//   frame: 3                      # the frame the robot is to capture next
//   pose: {translation: {x, y, z}, quaternion: {w, x, y, z}}   # as poses/
//   joints: {names: [slider_joint, shoulder_pan_joint, ...]}
//   trajectory:                   # from the joints the robot is at
//     - {positions: [...], velocities: [...], time_from_start: 0.0}
//     - ...
//
// or `status: done` with `reason: budget | exhausted | converged |
// unreachable`. Between calls the map, the planner's state and the budget
// are kept in CAPTURE/fvp-step/, replaced whole only once a step succeeded,
// so a failed call leaves it as it was.
//
// The first call needs frame 0 to show the tag: it finds the target cluster
// and the Attention Region, as fvp-run's initial view does. Errors (fvp::Error,
// nothing changed): a frame without a pose, frames that changed or vanished
// after they were integrated, more than one new frame. A frame taken away
// from the pose next.yaml asked for is integrated at its own pose, with a
// warning.

#include <filesystem>
#include <fvp/core/pose.hpp>
#include <fvp/planning/session.hpp>
#include <string>
#include <vector>

namespace fvp {

struct FolderStep {
  int integrated = -1;  // the frame integrated by this call (-1: none was new)
  bool done = false;    // next.yaml says done
  std::string reason;   // why, when done
  std::vector<std::string> warnings;
};

/// One step on `config.output`, the capture folder (its camera_info is the
/// camera). `base`: world <- the robot's slider base.
FolderStep stepFolder(const SessionConfig& config, const Pose& base);

/// CAPTURE/fvp-step, where the session's state is kept.
std::filesystem::path stepStateFolder(const std::filesystem::path& capture);

}  // namespace fvp
