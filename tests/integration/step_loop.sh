#!/usr/bin/env bash
# fvp-step driven by the example driver (scripts/step-driver.py, fvp-sim-capture
# as the robot) takes the same poses as fvp-run on the same scene and seed with
# --compute-time fixed; and bad input is refused without touching the state.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

scene=$WORK/scene.yaml
"$TOOLS/fvp-sim-scene" --topology central-leader --foliage low --seed 4 -o "$scene" 2>/dev/null
common=(--compute-time fixed --budget 120 --workspace "$SOURCE/data/robots/workspace.bt")
# PLANNER RUN STEP: fvp-run into RUN and the driven fvp-step loop into STEP take
# the same poses, frame for frame (fvp-run's are the in-memory ones it wrote).
same_poses() {
  "$TOOLS/fvp-run" --scene "$scene" --planner "$1" --seed 7 --scale 0.5 "${common[@]}" \
    -o "$2" --quiet 2> "$2.log" || { cat "$2.log" >&2; fail "fvp-run --planner $1"; }
  /usr/bin/python3 "$SOURCE/scripts/step-driver.py" "$scene" "$3" --steps 5 --seed 7 --scale 0.5 \
    --tools "$TOOLS" -- "${common[@]}" --planner "$1" > "$3.driver.log" 2>&1 \
    || { cat "$3.driver.log" >&2; fail "step-driver --planner $1"; }
  /usr/bin/python3 - "$2" "$3" "$1" <<'PY' || fail "$1: fvp-step and fvp-run took different poses"
import os, sys, yaml
run, step, planner = sys.argv[1:]
frames = sorted(os.listdir(os.path.join(step, "poses")))
assert len(frames) >= 6, f"only {len(frames)} frames"
for name in frames:
    a, b = (yaml.safe_load(open(os.path.join(f, "poses", name))) for f in (run, step))
    for part in ("translation", "quaternion"):
        for k in a[part]:
            assert abs(a[part][k] - b[part][k]) < 1e-6, (name, part, k, a[part][k], b[part][k])
print(f"step_loop {planner}: {len(frames)} frames, the same poses as fvp-run")
PY
}
same_poses fvp "$WORK/run" "$WORK/step"
# The whole-view planner also carries its fruitlet tracks from call to call.
same_poses fvp-whole "$WORK/run-whole" "$WORK/step-whole"

state() { (cd "$1/fvp-step" && find . -type f -exec sha1sum {} + | sort); }
expect_refused() {  # FOLDER WHAT PATTERN: exit 1, one line naming the file, state unchanged
  local before after
  before=$(state "$1")
  set +e
  "$TOOLS/fvp-step" "$1" > "$WORK/out" 2> "$WORK/err"
  local code=$?
  set -e
  [ $code -eq 1 ] || { cat "$WORK/err" >&2; fail "$2: exit $code, expected 1"; }
  [ "$(wc -l < "$WORK/err")" -eq 1 ] || { cat "$WORK/err" >&2; fail "$2: not one line"; }
  grep -q "$3" "$WORK/err" || { cat "$WORK/err" >&2; fail "$2: message lacks $3"; }
  after=$(state "$1")
  [ "$before" = "$after" ] || fail "$2: the state changed"
}
copy() { rm -rf "$WORK/$1"; cp -a "$WORK/step" "$WORK/$1"; echo "$WORK/$1"; }
next=$(sed -n 's/^frame: //p' "$WORK/step/next.yaml")
name=$(printf %06d "$next")

f=$(copy nopose)
cp "$f/images/left/000000.png" "$f/images/left/$name.png"
cp "$f/images/right/000000.png" "$f/images/right/$name.png"
expect_refused "$f" "a frame without a pose" "poses/$name.yaml"

f=$(copy changed)
cp "$f/images/left/000002.png" "$f/images/left/000001.png"
expect_refused "$f" "a changed frame" "images/left/000001.png: changed"

f=$(copy vanished)
rm "$f/poses/000003.yaml"
expect_refused "$f" "a vanished frame" "poses/000003.yaml: vanished"

f=$(copy twonew)
for k in "$next" $((next + 1)); do
  n=$(printf %06d "$k")
  for s in images/left images/right; do cp "$f/$s/000000.png" "$f/$s/$n.png"; done
  cp "$f/poses/000000.yaml" "$f/poses/$n.yaml"
done
expect_refused "$f" "two new frames" "one call integrates one frame"

# A frame taken 2 cm away from the pose asked for: integrated there, with a warning.
f=$(copy offpose)
/usr/bin/python3 - "$f" <<'PY'
import sys, yaml
folder = sys.argv[1]
pose = yaml.safe_load(open(f"{folder}/next.yaml"))["pose"]
pose["translation"]["x"] += 0.02
yaml.safe_dump({"poses": [pose]}, open(f"{folder}/off.yaml", "w"))
PY
"$TOOLS/fvp-sim-capture" --scene "$scene" --poses "$f/off.yaml" --first-frame "$next" \
  --session-seed 7 --scale 0.5 -o "$f" 2>/dev/null
"$TOOLS/fvp-step" "$f" 2> "$WORK/err" || { cat "$WORK/err" >&2; fail "off-pose frame"; }
grep -q "integrated at its own pose" "$WORK/err" || fail "no warning for an off-pose frame"

# Usage: a setting that differs from the session's is exit 2.
set +e
"$TOOLS/fvp-step" "$WORK/step" --budget 60 >/dev/null 2>&1; [ $? -eq 2 ] || fail "--budget change must exit 2"
"$TOOLS/fvp-step" --help >/dev/null || fail "--help"
set -e
echo "step_loop: ok"
