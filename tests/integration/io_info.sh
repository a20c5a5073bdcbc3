#!/usr/bin/env bash
# fvp-info on the hand-made capture folder tests/data/capture_handmade (written
# by hand in the docs/design.md#capture-folder format): the JSON must report it exactly,
# and each kind of damage must exit 1 naming the offending file.
set -euo pipefail
build=$1 source=$2
info=$build/tools/fvp-info
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$source/tests/data/capture_handmade" "$work/capture"

"$info" --json "$work/capture" > "$work/info.json"
python3 - "$work/info.json" <<'PY'
import json, sys
got = json.load(open(sys.argv[1]))
want = {"frames": 2, "width": 8, "height": 6, "fx": 1740, "fy": 1740, "cx": 3.5, "cy": 2.5,
        "baseline": 104.4 / 1740,
        "streams": {"images/left": 2, "images/right": 0, "disparities": 2, "masks": 2, "poses": 2},
        "attention": True, "ground_truth": False}
assert got == want, f"fvp-info --json reported {got}, expected {want}"
PY
"$info" "$work/capture" | grep -q "valid capture folder"

expect_failure() {  # expect_failure <words in the message> <command...>
  local words=$1; shift
  set +e
  "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  set -e
  [ "$rc" = 1 ] || { echo "expected exit 1, got $rc: $*"; cat "$work/err"; exit 1; }
  grep -q -- "$words" "$work/err" || { echo "message lacks '$words':"; cat "$work/err"; exit 1; }
}

cp -r "$work/capture" "$work/a" && rm "$work/a/masks/000001.png"
expect_failure "a/masks/000001.png: frame 000001 is missing from masks" "$info" "$work/a"

cp -r "$work/capture" "$work/b"
printf 'translation: {x: 0, y: 0, z: 0}\nquaternion: {w: .nan, x: 0, y: 0, z: 0}\n' > "$work/b/poses/000001.yaml"
expect_failure "b/poses/000001.yaml: key 'w' is not a finite number" "$info" "$work/b"

cp -r "$work/capture" "$work/c" && echo "not a png" > "$work/c/images/left/000000.png"
expect_failure "c/images/left/000000.png" "$info" "$work/c"

cp -r "$work/capture" "$work/d" && sed -i 's/image_width: 8/image_width: 9/' "$work/d/camera_info/left.yaml" "$work/d/camera_info/right.yaml"
expect_failure "disagrees with camera_info" "$info" "$work/d"

expect_failure "no such capture folder" "$info" "$work/none"
# Several folders: the good one is still reported, the exit code is 1.
expect_failure "1 of 2 failed" "$info" "$work/capture" "$work/a"
grep -q "valid capture folder" "$work/out"

set +e; "$info" --no-such-option > /dev/null 2>&1; rc=$?; set -e
[ "$rc" = 2 ] || { echo "bad usage should exit 2, got $rc"; exit 1; }
"$info" --help | grep -q "usage: fvp-info"
echo "fvp-info checks passed"
