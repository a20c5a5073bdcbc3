#pragma once
// Scratch folders for io tests.

#include <filesystem>
#include <string>

namespace fvp::test {

inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("fvp_io_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace fvp::test
