#pragma once
// For the options validate() tests of every module: set one field of a
// default-constructed struct past its limit and expect an fvp::Error that
// names that field.
#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <string>

namespace fvp::test {

template <class Options, class Set>
void expectRefused(Options options, Set&& set, const std::string& field) {
  set(options);
  try {
    options.validate();
    ADD_FAILURE() << field << " out of range was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace fvp::test
