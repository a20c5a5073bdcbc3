#!/usr/bin/env bash
# fvp-map end to end on a small simulated capture (exact disparities and
# instance masks from fvp-sim-capture --truth): map files, octovis-compatible
# coarse.bt, ROI voxels near the fruitlets, exit codes.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

"$TOOLS/fvp-map" --help | grep -q "coarse.bt" || fail "--help"
set +e
"$TOOLS/fvp-map" 2>/dev/null; [ $? -eq 2 ] || fail "no CAPTURE must exit 2"
"$TOOLS/fvp-map" "$WORK" --mode triple 2>/dev/null; [ $? -eq 2 ] || fail "bad --mode must exit 2"
"$TOOLS/fvp-map" "$WORK/a" "$WORK/b" -o "$WORK/m" 2>/dev/null; [ $? -eq 2 ] || fail "-o with two captures must exit 2"
"$TOOLS/fvp-map" "$WORK/none" -o "$WORK/m" 2>/dev/null; [ $? -eq 1 ] || fail "missing capture must exit 1"
set -e

if [ ! -x "$TOOLS/fvp-sim-scene" ] || [ ! -x "$TOOLS/fvp-sim-capture" ]; then
  echo "fvp-sim-* not built: skipping the capture part"
  exit 0
fi

# Scene, ground truth, two views of the target cluster 0.35 m away (looking
# along +y), and an Attention Region of 6 cm around the first fruitlet.
"$TOOLS/fvp-sim-scene" --seed 1 -o "$WORK/scene.yaml" --truth "$WORK/gt.yaml"
awk -v poses="$WORK/poses.yaml" -v att="$WORK/attention.yaml" '
  /center:/ { getline x; getline y; getline z; sub(/.*: /, "", x); sub(/.*: /, "", y);
              sub(/.*: /, "", z);
              q = "quaternion: {w: 0.7071067811865476, x: -0.7071067811865476, y: 0, z: 0}";
              print "poses:" > poses;
              printf "  - {translation: {x: %.6f, y: %.6f, z: %.6f}, %s}\n", x, y - 0.35, z, q > poses;
              printf "  - {translation: {x: %.6f, y: %.6f, z: %.6f}, %s}\n", x + 0.05, y - 0.34, z, q > poses;
              printf "center: {x: %.6f, y: %.6f, z: %.6f}\nradius: 0.06\n", x, y, z > att;
              exit }' "$WORK/gt.yaml"
[ -s "$WORK/attention.yaml" ] || fail "could not make the attention region"
"$TOOLS/fvp-sim-capture" --scene "$WORK/scene.yaml" --poses "$WORK/poses.yaml" -o "$WORK/cap" \
  --truth --no-wind --no-noise --scale 0.25 2>/dev/null
mkdir -p "$WORK/cap/disparities" "$WORK/cap/masks"
cp "$WORK"/cap/truth/disparity/*.tiff "$WORK/cap/disparities/"
cp "$WORK"/cap/truth/instances/*.png "$WORK/cap/masks/"

"$TOOLS/fvp-map" "$WORK/cap" --attention "$WORK/attention.yaml" -o "$WORK/maps" 2> "$WORK/log"
for f in coarse.bt coarse.ot fine.ot roi.ply map.yaml; do
  [ -s "$WORK/maps/$f" ] || fail "map folder lacks $f"
done
grep -q "2 frames" "$WORK/log" || fail "expected 2 frames: $(cat "$WORK/log")"
head -c 40 "$WORK/maps/coarse.bt" | grep -q "# Octomap OcTree binary file" || fail "coarse.bt header"
head -c 40 "$WORK/maps/fine.ot" | grep -q "# Octomap OcTree file" || fail "fine.ot header"
grep -q "^id RoiOcTree" "$WORK/maps/fine.ot" || fail "fine.ot tree type"
# OctoMap's own tools read coarse.bt (as octovis does).
if command -v bt2vrml > /dev/null; then
  (cd "$WORK" && bt2vrml maps/coarse.bt > /dev/null 2>&1) || fail "bt2vrml cannot read coarse.bt"
  [ -s "$WORK/maps/coarse.bt.wrl" ] || fail "bt2vrml wrote nothing"
fi

# ROI voxels exist and all lie within 2 cm of some ground-truth fruitlet centre.
vertices=$(awk '/^element vertex/ { print $3 }' "$WORK/maps/roi.ply")
[ "$vertices" -gt 20 ] || fail "only $vertices ROI voxels"
awk -v gt="$WORK/gt.yaml" '
  BEGIN { n = 0; while ((getline line < gt) > 0) if (line ~ /center:/) {
            getline x < gt; getline y < gt; getline z < gt;
            sub(/.*: /, "", x); sub(/.*: /, "", y); sub(/.*: /, "", z);
            cx[n] = x; cy[n] = y; cz[n] = z; n++ } }
  body { best = 1e9; for (i = 0; i < n; i++) {
           d = ($1 - cx[i])^2 + ($2 - cy[i])^2 + ($3 - cz[i])^2; if (d < best) best = d }
         if (best > 0.02^2) { print "far ROI voxel " $0; bad = 1 } }
  /end_header/ { body = 1 }
  END { exit bad }' "$WORK/maps/roi.ply" || fail "ROI voxel away from every fruitlet"

# Single-map mode writes the same file set; the default output is CAPTURE/map.
cp "$WORK/attention.yaml" "$WORK/cap/attention.yaml"
"$TOOLS/fvp-map" "$WORK/cap" --mode single_coarse 2>/dev/null
grep -q "mode: single_coarse" "$WORK/cap/map/map.yaml" || fail "single mode map.yaml"
[ -s "$WORK/cap/map/fine.ot" ] || fail "single mode fine.ot"
echo "ok: $vertices ROI voxels; $(cat "$WORK/log")"
