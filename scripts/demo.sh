#!/usr/bin/env bash
# The README's demo command: installs the dependencies, builds fvp, then on the
# embedded default scene (data/scenes/default.yaml) runs the FVP planner for
# the paper's two-minute budget, sizes every fruitlet of the target cluster,
# evaluates against the ground truth and prints the sizes beside the truth.
#   FVP_DEMO_OUT=DIR  where the capture folder goes (default build/demo)
#   FVP_DEMO_PLANNER  a Table I variant (default fvp)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "${FVP_JOBS:-2}"

bin=build/release/tools
out=${FVP_DEMO_OUT:-build/demo}
planner=${FVP_DEMO_PLANNER:-fvp}
capture=$out/capture
rm -rf "$capture"
mkdir -p "$out"

echo "== fvp-run: $planner on data/scenes/default.yaml, 120 s budget =="
"$bin/fvp-run" --scene data/scenes/default.yaml --planner "$planner" --budget 120 \
  --workspace data/robots/workspace.bt -o "$capture"
echo "== fvp-size =="
"$bin/fvp-size" "$capture"
echo "== fvp-eval: sizes beside the ground truth =="
"$bin/fvp-eval" --list "$capture"
echo "metrics:  $(cat "$capture/metrics.json")"
echo "plot:     $capture/sizes.svg"
echo "capture:  $capture (open coarse.bt in octovis; fvp-info $capture)"
