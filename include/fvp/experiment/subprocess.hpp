#pragma once
// Runs a program as a child process with its output in a log file. The
// experiment runs each trial in its own process: a crash or a leak in one
// trial cannot take the harness or another trial down, and per-process global
// state (OMPL's seeded RNG) stays per trial.

#include <filesystem>
#include <string>
#include <vector>

namespace fvp::experiment {

/// Runs argv[0] with `argv`, stdout and stderr appended to `log`; returns its
/// exit status (128 + signal when killed). fvp::Error when it cannot start.
int runProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// The last non-empty line of a text file ("" when none).
std::string lastLine(const std::filesystem::path& file);

/// Path of the running executable.
std::filesystem::path currentExecutable();

}  // namespace fvp::experiment
