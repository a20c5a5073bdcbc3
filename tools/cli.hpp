#pragma once
// Command-line plumbing shared by the fvp-* tools: options with --help,
// exit codes (0 ok, 1 bad input, 2 bad usage), and per-folder batch runs.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fvp/core/checked_number.hpp>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace fvp::cli {

/// Bad usage: unknown option, missing value or argument. Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// `usage` is the synopsis after the program name, e.g. "CAPTURE... [options]".
  Args(std::string program, std::string usage, std::string description);

  /// --name (no value).
  Args& flag(const std::string& name, const std::string& help);
  /// --name VALUE, with a default shown in --help ("" = no default: optional).
  Args& option(const std::string& name, const std::string& fallback, const std::string& help);
  /// Positional arguments: `min` required, `max` at most (-1 = any number).
  Args& positionals(const std::string& name, int min, int max, const std::string& help);

  /// Parses argv. Prints help and exits 0 on --help; throws UsageError on bad
  /// usage. "-o X" is read as "--out X" (or "--output X" when there is no --out).
  void parse(int argc, char** argv);

  bool has(const std::string& name) const;    // flag given, or option given/defaulted
  bool given(const std::string& name) const;  // on the command line, not defaulted
  std::string get(const std::string& name) const;
  /// A finite number; UsageError (exit 2) for "nan", "inf", "1e999", "1x".
  double number(const std::string& name) const;
  /// A finite number in `range`; UsageError naming the flag, range and value.
  double number(const std::string& name, const Range& range) const;
  /// An integer that fits an int; UsageError when it does not parse or overflows.
  long integer(const std::string& name) const;
  /// An integer in [lo, hi].
  long integer(const std::string& name, long lo, long hi) const;
  /// A random seed: an integer in [0, 2^63).
  long seed(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  const std::string& program() const { return program_; }
  std::string help() const;

 private:
  struct Spec {
    bool takes_value = false;
    std::string fallback;
    std::string help;
  };
  std::string program_, usage_, description_;
  std::string positional_name_, positional_help_;
  int min_positional_ = 0, max_positional_ = 0;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
  std::set<std::string> given_;
  std::vector<std::string> positional_;
};

/// The default of an option as --help shows it, taken from a default-constructed
/// options struct so the tools do not repeat the library's defaults as text:
/// `.option("tau", defaultText(association.tau), ...)`. A double gets the
/// shortest text that reads back exactly ("0.007", "120", not
/// "0.0070000000000000001" or "1.2e+02").
std::string defaultText(double value);
std::string defaultText(int value);
std::string defaultText(unsigned value);
std::string defaultText(std::uint64_t value);
/// For a flag read as an integer, 0 = false: "1" or "0".
std::string defaultText(bool value);

/// Runs `check` (an options struct's validate()), turning its fvp::Error into
/// a UsageError: options that came from flags are bad usage (exit 2).
template <class Check>
void asUsage(Check&& check) {
  try {
    check();
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

/// Runs a tool's body: returns its exit code, or prints "<program>: <error>"
/// and returns 1 for fvp::Error (bad input) and 2 for UsageError.
int run(const std::string& program, const std::function<int()>& body);

/// Processes each folder in turn with a progress line on stderr; a folder that
/// fails is reported and skipped. Returns 0 when all succeeded, else 1.
int forEachFolder(const std::string& program, const std::vector<std::string>& folders,
                  const std::function<void(const std::filesystem::path&)>& process);

}  // namespace fvp::cli
