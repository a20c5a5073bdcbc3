// The robot URDF, joint limits included.
#include <fvp/robot/robot_model.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fvp::fuzz::writeInput("robot.urdf", data, size);
  fvp::fuzz::expectCleanRefusal([&] { fvp::RobotModel::load(file); });
  return 0;
}
