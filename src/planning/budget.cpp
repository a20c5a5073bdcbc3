#include <ctime>
#include <fvp/core/error.hpp>
#include <fvp/planning/budget.hpp>

namespace fvp {

double CpuStopwatch::now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::Sampling:
      return "sampling";
    case Phase::Gain:
      return "gain";
    case Phase::Motion:
      return "motion";
    case Phase::MapUpdate:
      return "map_update";
    case Phase::Trajectory:
      return "trajectory";
    case Phase::Capture:
      return "capture";
  }
  return "?";
}

bool isComputePhase(Phase phase) { return phase != Phase::Trajectory && phase != Phase::Capture; }

ComputeTime parseComputeTime(const std::string& name) {
  if (name == "measured") return ComputeTime::Measured;
  if (name == "fixed") return ComputeTime::Fixed;
  throw Error("unknown compute-time mode '" + name + "' (measured, fixed)");
}

const char* computeTimeName(ComputeTime mode) {
  return mode == ComputeTime::Measured ? "measured" : "fixed";
}

Budget::Budget(double total_seconds, ComputeTime mode, const FixedCosts& fixed)
    : total_(total_seconds), mode_(mode), fixed_(fixed) {
  if (!(total_seconds >= 0)) throw Error("the time budget must be >= 0 seconds");
}

double Budget::cost(Phase phase, double measured_seconds) const {
  if (mode_ == ComputeTime::Measured || !isComputePhase(phase)) return measured_seconds;
  switch (phase) {
    case Phase::Sampling:
      return fixed_.sampling;
    case Phase::Gain:
      return fixed_.gain;
    case Phase::Motion:
      return fixed_.motion;
    case Phase::MapUpdate:
      return fixed_.map_update;
    default:
      return measured_seconds;
  }
}

double Budget::charge(Phase phase, double measured_seconds) {
  const double c = cost(phase, measured_seconds);
  used_ += c;
  per_phase_[static_cast<int>(phase)] += c;
  return c;
}

}  // namespace fvp
