#!/usr/bin/env bash
# The README's demo command: installs the dependencies, builds fvp, and runs
# the most complete job that exists. Once the closed loop exists this runs FVP
# on the embedded default scene for the two-minute budget, sizes and evaluates.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "${FVP_JOBS:-2}"
bin=build/release/tools
out=${FVP_DEMO_OUT:-build/demo}
mkdir -p "$out"
echo "== fvp-info on the hand-made capture folder =="
"$bin/fvp-info" tests/data/capture_handmade
