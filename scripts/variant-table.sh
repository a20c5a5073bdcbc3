#!/usr/bin/env bash
# Every Table I planner variant on one scene (default: the embedded default
# scene) for the two-minute budget, then sizing and evaluation; prints one
# markdown row per variant: views taken, candidates evaluated, the unknown
# volume inside the Attention Region before and after, and the metrics
# (n/a where fvp-eval has none, e.g. R² of fewer than two matches).
#   scripts/variant-table.sh [OUT] [SCENE]     (after scripts/test.sh or demo.sh built build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/variants}
scene=${2:-data/scenes/default.yaml}
bin=build/release/tools
mkdir -p "$out"

value() { sed -n "s/^$2: //p" "$1"; }
json() { sed -E "s/.*\"$2\": ([^,}]*).*/\1/" "$1"; }

echo "| variant | views | candidates | unknown before (cm³) | after (cm³) | MP (%) | MAE (mm) | MAPE (%) | R² |"
echo "|---|---|---|---|---|---|---|---|---|"
for variant in fvp nag-fvp sm-fvp-lr sm-fvp-hr rvp-lr rvp-hr rs eds; do
  capture=$out/$variant
  rm -rf "$capture"
  "$bin/fvp-run" --scene "$scene" --planner "$variant" --budget 120 \
    --workspace data/robots/workspace.bt -o "$capture" > "$out/$variant.log" 2>&1
  "$bin/fvp-size" "$capture" >> "$out/$variant.log" 2>&1
  "$bin/fvp-eval" "$capture" >> "$out/$variant.log" 2>&1
  s=$capture/session.yaml m=$capture/metrics.json
  awk -v v="$variant" -v views="$(value "$s" views)" -v cand="$(value "$s" candidates)" \
    -v u0="$(value "$s" initial_unknown_m3)" -v u1="$(value "$s" final_unknown_m3)" \
    -v mp="$(json "$m" mp)" -v mae="$(json "$m" mae_mm)" -v mape="$(json "$m" mape)" \
    -v r2="$(json "$m" r2)" \
    'function f(x, d) { return x == "null" ? "n/a" : sprintf("%." d "f", x) }
     BEGIN { printf "| %s | %d | %d | %.0f | %.0f | %s | %s | %s | %s |\n", v, views, cand,
                    u0 * 1e6, u1 * 1e6, f(mp, 1), f(mae, 3), f(mape, 2), f(r2, 3) }'
done
