#!/usr/bin/env bash
# The README's test command: installs the dependencies, configures, builds and
# runs the whole test suite with ctest, warnings as errors.
#   scripts/test.sh            # release build in build/release
#   FVP_PRESET=asan scripts/test.sh   # AddressSanitizer + UBSan build
# FVP_CTEST_ARGS runs a subset: ctest selections separated by "|", each run
# in turn, e.g. "-LE integration|-R integration.bad_input_matrix".
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${FVP_PRESET:-release}
jobs=${FVP_JOBS:-2}

scripts/install-deps.sh
# ccache, keyed on paths relative to the checkout, so a fresh clone reuses the
# objects of an earlier one (scripts/ccache-env.sh).
# shellcheck source=scripts/ccache-env.sh
. scripts/ccache-env.sh
cmake --preset "$preset" -DFVP_WERROR=ON "${launcher[@]}"
cmake --build --preset "$preset" -j "$jobs"
IFS='|' read -r -a selections <<< "${FVP_CTEST_ARGS:-}"
[ ${#selections[@]} -eq 0 ] && selections=("")
for selection in "${selections[@]}"; do
  # shellcheck disable=SC2086  # a selection is several ctest arguments
  ctest --preset "$preset" -j "$jobs" $selection
done
