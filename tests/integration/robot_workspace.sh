#!/usr/bin/env bash
# fvp-workspace: help and exit codes, the -o short form, and the same tree
# (byte for byte) for one seed whatever the thread count.
set -euo pipefail
build=$1 source=$2
tool=$build/tools/fvp-workspace
urdf=$source/data/robots/ur5_slider.urdf
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$tool" --help | grep -q -- "--samples"

"$tool" --urdf "$urdf" --samples 40000 --resolution 0.05 --seed 3 --threads 1 --quiet -o "$work/one.bt" > "$work/one.log"
"$tool" --urdf "$urdf" --samples 40000 --resolution 0.05 --seed 3 --threads 2 --quiet --output "$work/two.bt" > /dev/null
cmp "$work/one.bt" "$work/two.bt"
grep -q "40000 samples" "$work/one.log"
"$tool" --urdf "$urdf" --samples 40000 --resolution 0.05 --seed 4 --quiet -o "$work/other.bt" > /dev/null
if cmp -s "$work/one.bt" "$work/other.bt"; then echo "different seeds gave the same tree"; exit 1; fi

# Progress goes to stderr while it runs.
"$tool" --urdf "$urdf" --samples 20000 --resolution 0.05 -o "$work/progress.bt" 2> "$work/progress.err" > /dev/null
grep -q "20000 / 20000 samples" "$work/progress.err"

expect_exit() {  # expected-code command...
  local want=$1; shift
  set +e; "$@" > /dev/null 2> "$work/err"; local got=$?; set -e
  if [ "$got" != "$want" ]; then echo "exit $got, wanted $want: $*"; cat "$work/err"; exit 1; fi
}
echo '<robot name="broken"><link' > "$work/broken.urdf"
expect_exit 1 "$tool" --urdf "$work/broken.urdf" -o "$work/x.bt"
grep -q "broken.urdf" "$work/err"
expect_exit 1 "$tool" --urdf "$work/missing.urdf" -o "$work/x.bt"
expect_exit 2 "$tool" --urdf "$urdf"
expect_exit 2 "$tool" --urdf "$urdf" -o "$work/x.bt" --samples 0
expect_exit 2 "$tool" --urdf "$urdf" -o "$work/x.bt" --no-such-option
[ ! -e "$work/x.bt" ]
echo "robot_workspace: ok"
