#!/usr/bin/env bash
# fvp-run for all eight Table I variants and fvp-whole on every topology x
# foliage scene (81 runs), at a 12 s budget with a 1 s capture latency, half image scale and
# --compute-time fixed so that CI stays short; then fvp-plan on the map one of them wrote.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

# Usage errors exit 2, bad input exits 1.
set +e
"$TOOLS/fvp-run" --planner fvp -o "$WORK/x" >/dev/null 2>&1; [ $? -eq 2 ] || fail "missing --scene must exit 2"
"$TOOLS/fvp-run" --scene "$WORK/none.yaml" -o "$WORK/x" >/dev/null 2>&1; [ $? -eq 1 ] || fail "missing scene must exit 1"
"$TOOLS/fvp-run" --scene "$WORK/none.yaml" --planner nonesuch -o "$WORK/x" >/dev/null 2>&1; [ $? -eq 1 ] || fail "unknown planner must exit 1"
"$TOOLS/fvp-run" --help >/dev/null || fail "--help"
"$TOOLS/fvp-plan" --help >/dev/null || fail "fvp-plan --help"
set -e

variants=(fvp nag-fvp sm-fvp-lr sm-fvp-hr rvp-lr rvp-hr rs eds fvp-whole)
topologies=(spindle central-leader bi-axis)
foliages=(low medium high)
i=0
for topology in "${topologies[@]}"; do
  for foliage in "${foliages[@]}"; do
    scene=$WORK/$topology-$foliage.yaml
    "$TOOLS/fvp-sim-scene" --topology "$topology" --foliage "$foliage" --seed $((i + 1)) -o "$scene" 2>/dev/null
    i=$((i + 1))
    for variant in "${variants[@]}"; do
      out=$WORK/run-$variant-$topology-$foliage
      "$TOOLS/fvp-run" --scene "$scene" --planner "$variant" --budget 12 --capture-latency 1 -o "$out" --scale 0.5 \
        --compute-time fixed --workspace "$WORK/workspace.bt" --workspace-samples 100000 \
        --seed 3 --quiet 2> "$out.log" || { cat "$out.log" >&2; fail "$variant on $topology/$foliage"; }
      for f in run.csv attention.yaml ground_truth.yaml coarse.bt fine.ot session.yaml \
               poses/000000.yaml images/left/000000.png disparities/000000.tiff masks/000000.png; do
        [ -e "$out/$f" ] || fail "$variant on $topology/$foliage: no $f"
      done
      views=$(grep -c . <(ls "$out/poses"))
      [ "$views" -ge 2 ] || fail "$variant on $topology/$foliage: only $views views"
      tail -n 1 "$out.log"
      # Keep the work folder small; fvp-plan below reads the first run.
      [ "$out" = "$WORK/run-fvp-spindle-low" ] || rm -rf "$out/images" "$out/disparities"
    done
  done
done

# One planning step on the files of the first run.
first=$WORK/run-fvp-spindle-low
"$TOOLS/fvp-plan" "$first" --attention "$first/attention.yaml" --pose "$first/poses/000000.yaml" \
  --camera "$first" -o "$WORK/viewpoints.csv" --top 20 2>/dev/null
head -n 1 "$WORK/viewpoints.csv" | grep -q '^rank,x,y,z,qw,qx,qy,qz,target_x,target_y,target_z,distance,ig,cost,utility$' \
  || fail "viewpoints.csv header"
rows=$(($(wc -l < "$WORK/viewpoints.csv") - 1))
[ "$rows" -ge 1 ] && [ "$rows" -le 20 ] || fail "viewpoints.csv has $rows rows"
# The whole-view planner ranks against the fruitlets its session tracked.
whole=$WORK/run-fvp-whole-spindle-low
[ "$(wc -l < "$whole/fruitlets.csv")" -ge 2 ] || fail "fvp-whole: no fruitlet tracked"
"$TOOLS/fvp-plan" "$whole" --planner fvp-whole --fruitlets "$whole/fruitlets.csv" \
  --attention "$whole/attention.yaml" --pose "$whole/poses/000000.yaml" --camera "$whole" \
  -o "$WORK/whole.csv" 2>/dev/null || fail "fvp-plan --planner fvp-whole --fruitlets"
[ "$(wc -l < "$WORK/whole.csv")" -ge 2 ] || fail "fvp-plan fvp-whole: no viewpoint"
echo "planning_variants: ok"
