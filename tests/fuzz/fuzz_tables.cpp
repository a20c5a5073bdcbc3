// Every CSV table reader and metrics.json on the same bytes.
#include <fvp/io/tables.hpp>
#include <fvp/planning/run_log.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fvp::fuzz::writeInput("table.csv", data, size);
  using fvp::fuzz::expectCleanRefusal;
  expectCleanRefusal([&] { fvp::readCentroids(file); });
  expectCleanRefusal([&] { fvp::readRegistration(file); });
  expectCleanRefusal([&] { fvp::readAssociations(file); });
  expectCleanRefusal([&] { fvp::readEllipses(file); });
  expectCleanRefusal([&] { fvp::readSizes(file); });
  expectCleanRefusal([&] { fvp::readRunCsv(file); });
  expectCleanRefusal([&] { fvp::readMetrics(file); });
  return 0;
}
