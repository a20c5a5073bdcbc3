#pragma once
// Options structs validate themselves in one place, as Ceres's
// Solver::Options::IsValid does: each has a validate() that checks every
// field against its documented range, and the algorithm that takes the
// struct calls it before any work. A library user who sets a field out of
// range gets one fvp::Error naming the struct, the field and the value, not
// a wrong answer or a hang.

#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <string>

namespace fvp {

/// Throws "<owner>: <field> must be <range>, not <value>" unless `value` is
/// finite and in `range`.
inline void requireOption(const char* owner, const char* field, double value, const Range& range) {
  const std::string problem = rangeProblem(value, range);
  if (!problem.empty()) throw Error(std::string(owner) + ": " + field + " " + problem);
}

}  // namespace fvp
