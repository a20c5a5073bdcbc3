#include "cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fvp/core/error.hpp>
#include <iostream>
#include <limits>
#include <sstream>

namespace fvp::cli {

Args::Args(std::string program, std::string usage, std::string description)
    : program_(std::move(program)), usage_(std::move(usage)), description_(std::move(description)) {
  flag("help", "show this help and exit");
}

Args& Args::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = {false, "", help};
  return *this;
}

Args& Args::option(const std::string& name, const std::string& fallback, const std::string& help) {
  order_.push_back(name);
  specs_[name] = {true, fallback, help};
  if (!fallback.empty()) values_[name] = fallback;
  return *this;
}

Args& Args::positionals(const std::string& name, int min, int max, const std::string& help) {
  positional_name_ = name;
  positional_help_ = help;
  min_positional_ = min;
  max_positional_ = max;
  return *this;
}

void Args::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    // "-o" is the short form of the tool's output option, --out or --output.
    if (arg == "-o") arg = specs_.count("out") ? "--out" : "--output";
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    const auto eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const auto spec = specs_.find(name);
    if (spec == specs_.end()) throw UsageError("unknown option --" + name);
    if (name == "help") {
      std::cout << help();
      std::exit(0);
    }
    if (spec->second.takes_value && !inline_value) {
      if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
      value = argv[++i];
    } else if (!spec->second.takes_value && inline_value) {
      throw UsageError("option --" + name + " takes no value");
    }
    values_[name] = value;
    given_.insert(name);
  }
  const int n = static_cast<int>(positional_.size());
  if (n < min_positional_)
    throw UsageError("missing " + (positional_name_.empty() ? "argument" : positional_name_));
  if (max_positional_ >= 0 && n > max_positional_) throw UsageError("too many arguments");
}

bool Args::has(const std::string& name) const { return values_.count(name) > 0; }
bool Args::given(const std::string& name) const { return given_.count(name) > 0; }

std::string Args::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("option --" + name + " is required");
  return it->second;
}

double Args::number(const std::string& name) const {
  const std::string text = get(name);
  const auto value = parseFinite(text);
  if (!value) throw UsageError("--" + name + " wants a finite number, not '" + text + "'");
  return *value;
}

double Args::number(const std::string& name, const Range& range) const {
  const double value = number(name);
  if (!range.contains(value))
    throw UsageError("--" + name + " must be " + range.describe() + ", not '" + get(name) + "'");
  return value;
}

long Args::integer(const std::string& name) const {
  return integer(name, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
}

long Args::integer(const std::string& name, long lo, long hi) const {
  const std::string text = get(name);
  if (!parseInteger(text, std::numeric_limits<long long>::min(),
                    std::numeric_limits<long long>::max()))
    throw UsageError("--" + name + " wants an integer, not '" + text + "'");
  const auto value = parseInteger(text, lo, hi);
  if (!value)
    throw UsageError("--" + name + " must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], not '" + text + "'");
  return static_cast<long>(*value);
}

long Args::seed(const std::string& name) const {
  return integer(name, 0, std::numeric_limits<long>::max());
}

std::string Args::help() const {
  std::ostringstream out;
  out << "usage: " << program_ << " " << usage_ << "\n\n" << description_ << "\n";
  if (!positional_name_.empty())
    out << "\n  " << positional_name_ << "\n      " << positional_help_ << "\n";
  out << "\noptions:\n";
  for (const auto& name : order_) {
    const Spec& spec = specs_.at(name);
    out << "  --" << name << (spec.takes_value ? " VALUE" : "") << "\n      " << spec.help;
    if (!spec.fallback.empty()) out << " (default: " << spec.fallback << ")";
    out << "\n";
  }
  return out.str();
}

std::string defaultText(double value) {
  char text[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  // %g writes a whole number with more digits than its precision as "1.2e+02".
  if (std::strchr(text, 'e') && value == std::floor(value) && std::fabs(value) < 1e15)
    std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

std::string defaultText(int value) { return std::to_string(value); }
std::string defaultText(unsigned value) { return std::to_string(value); }
std::string defaultText(std::uint64_t value) { return std::to_string(value); }
std::string defaultText(bool value) { return value ? "1" : "0"; }

int run(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << program << ": " << e.what() << " (see " << program << " --help)\n";
    return 2;
  } catch (const fvp::Error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

int forEachFolder(const std::string& program, const std::vector<std::string>& folders,
                  const std::function<void(const std::filesystem::path&)>& process) {
  int failed = 0;
  const std::size_t total = folders.size();
  for (std::size_t i = 0; i < total; ++i) {
    if (total > 1) std::cerr << "[" << i + 1 << "/" << total << "] " << folders[i] << "\n";
    try {
      process(folders[i]);
    } catch (const UsageError&) {
      throw;  // bad flags fail every folder alike: exit 2, not a per-folder failure
    } catch (const std::exception& e) {
      std::cerr << program << ": " << e.what() << "\n";
      ++failed;
    }
  }
  if (total > 1 && failed) std::cerr << program << ": " << failed << " of " << total << " failed\n";
  return failed ? 1 : 0;
}

}  // namespace fvp::cli
