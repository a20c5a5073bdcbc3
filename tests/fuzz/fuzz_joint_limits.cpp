// The joint-limits YAML (MoveIt's joint_limits.yaml layout), the robot-time model's input.
#include <fvp/robot/joint_limits.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fvp::fuzz::writeInput("joint_limits.yaml", data, size);
  fvp::fuzz::expectCleanRefusal([&] { fvp::JointLimits::load(file); });
  return 0;
}
