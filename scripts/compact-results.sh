#!/usr/bin/env bash
# Copies what re-tabulating and resuming need from an fvp-experiment results
# folder: each finished trial's metrics.json, sizes.csv, ground_truth.yaml and
# session.yaml, and the tables and plots; not the maps, poses or logs (about
# 30 MB per trial). This is how results/paper/ is kept in git.
#   scripts/compact-results.sh RESULTS DEST
#   build/release/tools/fvp-experiment --preset paper -o DEST --tabulate   # the same table
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: scripts/compact-results.sh RESULTS DEST" >&2
  exit 2
fi
src=$1 dst=$2
[ -d "$src/trials" ] || { echo "compact-results: $src: no trials/ folder (not an fvp-experiment output)" >&2; exit 1; }
mkdir -p "$dst"
count=0
while read -r metrics; do
  trial=$(dirname "$metrics")
  mkdir -p "$dst/$trial"
  for f in metrics.json sizes.csv ground_truth.yaml session.yaml; do
    [ -f "$src/$trial/$f" ] && cp "$src/$trial/$f" "$dst/$trial/"
  done
  count=$((count + 1))
done < <(cd "$src" && find trials -name metrics.json | sort)
for f in table.md table.csv trials.csv; do
  [ -f "$src/$f" ] && cp "$src/$f" "$dst/"
done
[ -d "$src/plots" ] && cp -r "$src/plots" "$dst/"
echo "compact-results: $count finished trials copied to $dst"
