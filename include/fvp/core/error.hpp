#pragma once
// The one exception type of fvp: what went wrong, and with which file.

#include <exception>
#include <filesystem>
#include <new>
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

/// Runs `body`; an error that names no file, or any third-party exception
/// (yaml-cpp, OpenCV, OctoMap, std::), is rethrown as fvp::Error about `file`,
/// so every message says which file it concerns.
template <class Body>
auto withFile(const std::filesystem::path& file, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error& e) {
    if (!e.path().empty()) throw;
    throw Error(file, e.problem());
  } catch (const std::bad_alloc&) {
    throw Error(file, "needs more memory than is available");
  } catch (const std::exception& e) {
    throw Error(file, e.what());
  }
}

}  // namespace fvp
