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
