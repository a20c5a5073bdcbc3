#pragma once
// Shared by the libFuzzer targets: every fvp reader takes a path, so each
// input is written to a file in a private folder and read back. A reader may
// refuse the input with fvp::Error (that is its job); anything else escaping
// it (a third-party exception without the file's name, a crash, a sanitizer
// report, a hang) is a finding.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fvp/core/error.hpp>
#include <string>

namespace fvp::fuzz {

/// A folder of this process, removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("fvp-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes `size` bytes to scratch()/name and returns its path.
inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data,
                                        std::size_t size) {
  const auto file = scratch() / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

/// Runs `read`; fvp::Error is an accepted refusal and must name a file.
template <class Read>
void expectCleanRefusal(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    if (e.path().empty()) std::abort();  // every reader error must name its file
  }
}

}  // namespace fvp::fuzz
