#pragma once
// The one exception type of fvp: what went wrong, and with which file.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fvp {

class Error : public std::runtime_error {
 public:
  /// An error about a file: what() reads "<path>: <problem>".
  Error(const std::filesystem::path& path, const std::string& problem)
      : std::runtime_error(path.string() + ": " + problem), path_(path), problem_(problem) {}

  /// An error not tied to a file (bad argument, failed solver, ...).
  explicit Error(const std::string& problem) : std::runtime_error(problem), problem_(problem) {}

  const std::filesystem::path& path() const noexcept { return path_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::filesystem::path path_;
  std::string problem_;
};

}  // namespace fvp
