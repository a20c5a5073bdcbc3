#!/usr/bin/env bash
# Small form of the perception evaluation against simulator truth (issue 4):
# two scenes through fvp-sim-scene, fvp-sim-capture --truth, fvp-disparity,
# fvp-segment and fvp-target, measured by the SimEvaluation test. The full
# study is the same test with FVP_PERCEPTION_SIM_SCENES=30 (see its header).
set -euo pipefail
BUILD=$1
TESTS=$BUILD/tests/fvp_perception_tests
for f in "$TESTS" "$BUILD/tools/fvp-sim-capture" "$BUILD/tools/fvp-target"; do
  if [ ! -x "$f" ]; then echo "SKIP: $f not built"; exit 0; fi
done
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
FVP_PERCEPTION_SIM_SCENES=2 FVP_PERCEPTION_SIM_DIR=$WORK \
  "$TESTS" --gtest_filter='SimEvaluation.*' | grep -v "no centroid"
