#!/usr/bin/env bash
# The README's test command: installs the dependencies, configures, builds and
# runs the whole test suite with ctest, warnings as errors.
#   scripts/test.sh            # release build in build/release
#   FVP_PRESET=asan scripts/test.sh   # AddressSanitizer + UBSan build
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${FVP_PRESET:-release}
jobs=${FVP_JOBS:-2}

scripts/install-deps.sh
cmake --preset "$preset" -DFVP_WERROR=ON
cmake --build --preset "$preset" -j "$jobs"
ctest --preset "$preset" -j "$jobs"
