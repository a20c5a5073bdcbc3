#pragma once
// The one validation layer for numbers read from files and flags: text must
// parse whole as a finite number, integers must fit without overflow, and a
// value can be checked against its documented range. Readers (CSV, YAML,
// command line) call these and turn the problem text into their own error,
// which names the file, key or column, and the value.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

namespace fvp {

/// A number for a message: short, and "nan"/"inf" spelled out.
inline std::string numberText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

/// An interval a value must lie in, with ends open or closed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "in (0, 1]", "> 0", "finite", ...
  std::string describe() const {
    const double big = std::numeric_limits<double>::max();
    if (lo < -big && hi > big) return "finite";
    if (hi >= big) return (lo_open ? "> " : ">= ") + numberText(lo);
    return std::string("in ") + (lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
           (hi_open ? ")" : "]");
  }

  /// (0, max]: a size, a distance, a duration.
  static Range positive(double max = std::numeric_limits<double>::max()) {
    return {0, max, true, false};
  }
  /// [0, max].
  static Range nonNegative(double max = std::numeric_limits<double>::max()) {
    return {0, max, false, false};
  }
  /// [lo, hi].
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (0, 1]: a fraction that cannot be zero.
  static Range unitPositive() { return {0, 1, true, false}; }
  /// (0, 1): a probability strictly between certainties.
  static Range openUnit() { return {0, 1, true, true}; }
  /// Any finite number.
  static Range finite() { return {}; }
};

/// The whole of `text` as a finite double; nullopt for "", "1x", "nan", "inf", "1e999".
inline std::optional<double> parseFinite(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// The whole of `text` as an integer in [lo, hi] (decimal, no overflow); nullopt otherwise.
inline std::optional<long long> parseInteger(const std::string& text, long long lo, long long hi) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || value < lo || value > hi) return std::nullopt;
  return value;
}

/// Whether `value` is a whole number that fits an int (NaN and inf do not).
inline bool fitsInt(double value) {
  return value == std::floor(value) && value >= std::numeric_limits<int>::min() &&
         value <= std::numeric_limits<int>::max();
}

/// Empty when `value` is finite and in `range`, else "must be <range>, not <value>".
inline std::string rangeProblem(double value, const Range& range) {
  if (std::isfinite(value) && range.contains(value)) return {};
  return "must be " + range.describe() + ", not " + numberText(value);
}

}  // namespace fvp
