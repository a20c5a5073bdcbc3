#!/usr/bin/env bash
# Installs fvp into a temporary prefix, then configures, builds and runs the
# consumer project of tests/integration/consumer against it.
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/fvp-info"
test -f "$work/prefix/include/fvp/io/capture_folder.hpp"
test -d "$work/prefix/share/fvp"
cmake -S "$source/tests/integration/consumer" -B "$work/build" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j2 > "$work/build.log"
mkdir "$work/run"
"$work/build/consumer" "$work/run"
# The README's sizing example on the hand-made capture writes what fvp-size
# writes there.
cp -r "$source/tests/data/capture_handmade" "$work/capture"
cp -r "$source/tests/data/capture_handmade" "$work/by-tool"
"$work/build/size_folder" "$work/capture" > "$work/size_folder.txt"
"$work/prefix/bin/fvp-size" "$work/by-tool" 2> /dev/null
cmp "$work/capture/sizes.csv" "$work/by-tool/sizes.csv"
[ "$(grep -c '^fruitlet ' "$work/size_folder.txt")" -eq "$(($(wc -l < "$work/by-tool/sizes.csv") - 1))" ]
FVP_DATA_DIR="$work/prefix/share/fvp" "$work/build/plan_step"
# Planning without the simulator: neither the robot-facing tools nor a
# program linking fvp::planning load Embree, and the exported target does
# not depend on fvp::sim.
for binary in "$work/prefix/bin/fvp-plan" "$work/prefix/bin/fvp-step" "$work/build/plan_step"; do
  if ldd "$binary" | grep -qi embree; then echo "$binary loads Embree" >&2; exit 1; fi
done
if grep -A3 "fvp::planning PROPERTIES" "$work/prefix/lib/cmake/fvp/"*.cmake | grep -q "fvp::sim"; then
  echo "the exported fvp::planning depends on fvp::sim" >&2
  exit 1
fi
echo "package_consumer: ok (fvp-plan, fvp-step and fvp::planning load no Embree)"
