// One target per YAML reader, chosen at build time by FVP_FUZZ_READER:
// camera_info, pose, pose_list, attention, ground_truth, scene, planner_config.
#include <fvp/io/attention_io.hpp>
#include <fvp/io/camera_info_io.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/pose_io.hpp>
#include <fvp/planning/planner_config.hpp>
#include <fvp/sim/scene.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fvp::fuzz::writeInput("input.yaml", data, size);
  fvp::fuzz::expectCleanRefusal([&] { FVP_FUZZ_READER(file); });
  return 0;
}
