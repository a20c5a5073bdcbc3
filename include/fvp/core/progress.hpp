#pragma once
// A progress line for long runs: "label [#####.....] 3/24  elapsed 1m02s
// remaining 7m10s  note", redrawn in place on a terminal and printed once per
// step otherwise (logs stay readable). Thread-safe.

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

namespace fvp {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total, std::ostream& out);
  /// Marks `steps` more done (of those still to do) and redraws.
  void advance(std::size_t steps = 1, const std::string& note = "");
  /// Steps that will not be run (already done earlier): counted as done but
  /// not used for the remaining-time estimate.
  void skip(std::size_t steps);
  void finish();

  /// "1h02m", "3m05s", "42s".
  static std::string formatDuration(double seconds);

 private:
  void draw(const std::string& note);

  std::string label_;
  std::size_t total_, done_ = 0, skipped_ = 0;
  std::ostream& out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace fvp
