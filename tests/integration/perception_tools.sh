#!/usr/bin/env bash
# fvp-disparity, fvp-segment and fvp-target on a small simulated capture:
# exit codes (0 ok, 1 bad input, 2 bad usage), outputs written, and nothing
# written when fvp-target fails.
set -euo pipefail
BUILD=$1
TOOLS=$BUILD/tools
for tool in fvp-disparity fvp-segment fvp-target fvp-sim-scene fvp-sim-capture; do
  if [ ! -x "$TOOLS/$tool" ]; then echo "SKIP: $tool not built"; exit 0; fi
done
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect_exit() {  # expect_exit CODE command...
  local want=$1; shift
  set +e; "$@" >"$WORK/out.txt" 2>&1; local got=$?; set -e
  [ "$got" = "$want" ] || { cat "$WORK/out.txt"; fail "'$*' exited $got, expected $want"; }
}

for tool in fvp-disparity fvp-segment fvp-target; do
  expect_exit 0 "$TOOLS/$tool" --help
  expect_exit 2 "$TOOLS/$tool"
  expect_exit 2 "$TOOLS/$tool" "$WORK" --no-such-option
  expect_exit 1 "$TOOLS/$tool" "$WORK/missing"
done

# A scene and its frontal view at 0.38 m (as fvp::sim::frontalView: camera on
# the -y side of the target cluster's centre, looking along +y, z up).
"$TOOLS/fvp-sim-scene" --topology central-leader --foliage low --seed 101 -o "$WORK/scene.yaml" \
  --truth "$WORK/truth.yaml" 2>/dev/null
awk '/^fruitlets:/ {f = 1; next} /^[a-z]/ {f = 0}
     f && $1 == "x:" {x += $2; n++} f && $1 == "y:" {y += $2} f && $1 == "z:" {z += $2}
     END {printf "poses:\n  - translation: {x: %.6f, y: %.6f, z: %.6f}\n", x/n, y/n - 0.38, z/n;
          printf "    quaternion: {w: 0.7071067811865476, x: -0.7071067811865476, y: 0, z: 0}\n"}' \
  "$WORK/truth.yaml" > "$WORK/poses.yaml"
"$TOOLS/fvp-sim-capture" --scene "$WORK/scene.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap" \
  --threads 2 --scale 0.5 2>/dev/null
CAP=$WORK/cap

# Later stages before earlier ones: a clear error naming the missing file.
expect_exit 1 "$TOOLS/fvp-segment" "$CAP"
grep -q "fvp-disparity" "$WORK/out.txt" || fail "fvp-segment does not point to fvp-disparity"

expect_exit 0 "$TOOLS/fvp-disparity" "$CAP"
[ -f "$CAP/disparities/000000.tiff" ] || fail "no disparity written"
expect_exit 0 "$TOOLS/fvp-segment" --centroids "$CAP"
[ -f "$CAP/masks/000000.png" ] || fail "no mask written"
head -1 "$CAP/centroids.csv" | grep -q "^frame,detection,x,y,z,points" || fail "bad centroids.csv"
[ "$(wc -l < "$CAP/centroids.csv")" -gt 1 ] || fail "no centroids"

# A tag id that is not there: exit 1, no attention.yaml.
expect_exit 1 "$TOOLS/fvp-target" "$CAP" --tag-id 99
grep -q "no AprilTag" "$WORK/out.txt" || fail "fvp-target's error does not name the tag"
[ ! -e "$CAP/attention.yaml" ] || fail "attention.yaml written despite the error"
# No cluster near the tag within 1 mm: exit 1, nothing written.
expect_exit 1 "$TOOLS/fvp-target" "$CAP" --max-tag-distance 0.001 --preview "$WORK/p.png"
[ ! -e "$CAP/attention.yaml" ] && [ ! -e "$WORK/p.png" ] || fail "output written despite the error"

expect_exit 0 "$TOOLS/fvp-target" "$CAP" --preview "$WORK/preview.png"
grep -q "^radius:" "$CAP/attention.yaml" || fail "attention.yaml has no radius"
grep -q "^tag:" "$CAP/attention.yaml" || fail "attention.yaml has no tag pose"
[ -s "$WORK/preview.png" ] || fail "no preview"
# The sphere holds the tag's cluster: its centre lies within 10 cm of the tag.
awk '/^center:/ {c = 1} /^tag:/ {c = 0; t = 1}
     c && $1 == "x:" {cx = $2} c && $1 == "y:" {cy = $2} c && $1 == "z:" {cz = $2}
     t && $1 == "x:" && !tx {tx = $2} t && $1 == "y:" && !ty {ty = $2} t && $1 == "z:" && !tz {tz = $2}
     END {d = sqrt((cx-tx)^2 + (cy-ty)^2 + (cz-tz)^2); exit !(d < 0.10)}' "$CAP/attention.yaml" \
  || fail "Attention Region far from the tag"

# Centroids inside the Attention Region only, once attention.yaml exists.
expect_exit 0 "$TOOLS/fvp-segment" --centroids-only "$CAP"
echo "OK"
