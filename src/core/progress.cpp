#include <unistd.h>

#include <cstdio>
#include <fvp/core/progress.hpp>
#include <iostream>

namespace fvp {

ProgressBar::ProgressBar(std::string label, std::size_t total, std::ostream& out)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      terminal_((&out == &std::cerr && ::isatty(2)) || (&out == &std::cout && ::isatty(1))),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::advance(std::size_t steps, const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += steps;
  draw(note);
}

void ProgressBar::skip(std::size_t steps) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += steps;
  skipped_ += steps;
  if (steps) draw("skipped " + std::to_string(steps) + " already done");
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_) out_ << "\n";
  out_.flush();
}

std::string ProgressBar::formatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

void ProgressBar::draw(const std::string& note) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t run = done_ - skipped_, left = total_ > done_ ? total_ - done_ : 0;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  std::string line = label_ + " [" + std::string(filled, '#') + std::string(kWidth - filled, '.') +
                     "] " + std::to_string(done_) + "/" + std::to_string(total_) + "  elapsed " +
                     formatDuration(elapsed);
  if (run > 0 && left > 0) line += "  remaining " + formatDuration(elapsed / run * left);
  if (!note.empty()) line += "  " + note;
  if (terminal_)
    out_ << "\r\033[K" << line << std::flush;
  else
    out_ << line << std::endl;
}

}  // namespace fvp
