#!/usr/bin/env bash
# fvp-sim-scene and fvp-sim-capture end to end: determinism, the capture
# folder layout, truth files, exit codes.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

# --help and bad usage.
"$TOOLS/fvp-sim-scene" --help | grep -q topology || fail "scene --help"
"$TOOLS/fvp-sim-capture" --help | grep -q poses || fail "capture --help"
set +e
"$TOOLS/fvp-sim-scene" --topology palmette -o "$WORK/x.yaml" 2>/dev/null; [ $? -eq 2 ] || fail "bad topology must exit 2"
"$TOOLS/fvp-sim-scene" --seed 1 2>/dev/null; [ $? -eq 2 ] || fail "missing -o must exit 2"
"$TOOLS/fvp-sim-capture" --scene "$WORK/none.yaml" --poses "$WORK/none.yaml" -o "$WORK/c" 2>/dev/null
[ $? -eq 1 ] || fail "missing scene must exit 1"
set -e

# Same seed, byte-identical scene; the embedded default scene is seed 1.
"$TOOLS/fvp-sim-scene" --topology spindle --foliage medium --seed 1 -o "$WORK/a.yaml" --truth "$WORK/gt.yaml"
"$TOOLS/fvp-sim-scene" --topology spindle --foliage medium --seed 1 -o "$WORK/b.yaml"
cmp -s "$WORK/a.yaml" "$WORK/b.yaml" || fail "same seed gave different scene files"
cmp -s "$WORK/a.yaml" "$SOURCE/data/scenes/default.yaml" || fail "data/scenes/default.yaml is stale"
grep -q "tag36h11" "$WORK/gt.yaml" || fail "ground truth lacks the tag"
"$TOOLS/fvp-sim-scene" --topology bi-axis --foliage high --seed 2 -o "$WORK/c.yaml"
cmp -s "$WORK/a.yaml" "$WORK/c.yaml" && fail "different scenes are identical"

# Two poses in front of the first target fruitlet (from the ground truth),
# looking along +y (quaternion: -90 degrees about x).
awk '/center:/ { getline x; getline y; getline z; sub(/.*: /, "", x); sub(/.*: /, "", y);
                 sub(/.*: /, "", z);
                 q = "quaternion: {w: 0.7071067811865476, x: -0.7071067811865476, y: 0, z: 0}";
                 print "poses:";
                 printf "  - {translation: {x: %.6f, y: %.6f, z: %.6f}, %s}\n", x, y - 0.35, z, q;
                 printf "  - {translation: {x: %.6f, y: %.6f, z: %.6f}, %s}\n", x + 0.04, y - 0.4, z, q;
                 exit }' "$WORK/gt.yaml" > "$WORK/poses.yaml"
grep -q translation "$WORK/poses.yaml" || fail "could not make poses"

"$TOOLS/fvp-sim-capture" --scene "$WORK/a.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap" \
  --truth --preview --scale 0.25 --seed 4 2>/dev/null
for f in camera_info/left.yaml camera_info/right.yaml images/left/000000.png images/right/000001.png \
         poses/000001.yaml ground_truth.yaml truth/depth/000000.tiff truth/disparity/000001.tiff \
         truth/instances/000000.png truth/instances.yaml truth/wind.yaml preview/000001.png; do
  [ -s "$WORK/cap/$f" ] || fail "capture lacks $f"
done
cmp -s "$WORK/gt.yaml" "$WORK/cap/ground_truth.yaml" || fail "capture ground truth differs from --truth"
if [ -x "$TOOLS/fvp-info" ]; then
  "$TOOLS/fvp-info" "$WORK/cap" > /dev/null || fail "fvp-info rejects the capture"
fi

# Same seed, same images; --no-wind --no-noise changes them.
"$TOOLS/fvp-sim-capture" --scene "$WORK/a.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap2" \
  --scale 0.25 --seed 4 2>/dev/null
cmp -s "$WORK/cap/images/left/000001.png" "$WORK/cap2/images/left/000001.png" || fail "same seed, different image"
"$TOOLS/fvp-sim-capture" --scene "$WORK/a.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap3" \
  --scale 0.25 --seed 4 --no-wind --no-noise 2>/dev/null
cmp -s "$WORK/cap/images/left/000001.png" "$WORK/cap3/images/left/000001.png" && fail "--no-noise changed nothing"
# An existing capture is not overwritten by accident; --overwrite replaces it.
set +e
"$TOOLS/fvp-sim-capture" --scene "$WORK/a.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap" \
  --scale 0.25 2>/dev/null
[ $? -eq 1 ] || fail "writing into an existing capture must exit 1"
set -e
head -2 "$WORK/poses.yaml" > "$WORK/one_pose.yaml"
"$TOOLS/fvp-sim-capture" --scene "$WORK/a.yaml" --poses "$WORK/one_pose.yaml" -o "$WORK/cap" \
  --scale 0.25 --overwrite 2>/dev/null
[ ! -e "$WORK/cap/images/left/000001.png" ] || fail "--overwrite left a stale frame"
[ ! -e "$WORK/cap/truth" ] || fail "--overwrite left stale truth"

echo "sim_capture: ok"
