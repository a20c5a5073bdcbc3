#!/usr/bin/env bash
# Copies what re-tabulating and resuming need from an fvp-experiment results
# folder: each finished trial's metrics.json, sizes.csv, ground_truth.yaml and
# session.yaml, the same of its budget prefixes (budget-<t>/, with prefix.yaml),
# and the tables, curves and plots; not the maps, poses or logs (about 30 MB
# per trial). This is how results/ keeps its runs in git.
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
  for f in metrics.json sizes.csv ground_truth.yaml session.yaml fruitlets.csv run.csv attention.yaml; do
    [ -f "$src/$trial/$f" ] && cp "$src/$trial/$f" "$dst/$trial/"
  done
  # The joint-limits file as installed or in the source tree, without the machine's prefix.
  [ -f "$dst/$trial/session.yaml" ] &&
    sed -i -E 's|file: /.*/share/fvp/|file: share/fvp/|; s|file: /.*/data/robots/|file: data/robots/|' \
      "$dst/$trial/session.yaml"
  for prefix in "$src/$trial"/budget-*; do
    [ -d "$prefix" ] || continue
    mkdir -p "$dst/$trial/$(basename "$prefix")"
    for f in metrics.json sizes.csv ground_truth.yaml prefix.yaml; do
      [ -f "$prefix/$f" ] && cp "$prefix/$f" "$dst/$trial/$(basename "$prefix")/"
    done
  done
  count=$((count + 1))
done < <(cd "$src" && find trials -mindepth 3 -maxdepth 3 -name metrics.json | sort)
for f in table.md table.csv trials.csv curves.csv; do
  [ -f "$src/$f" ] && cp "$src/$f" "$dst/"
done
for d in plots tables; do
  [ -d "$src/$d" ] && cp -r "$src/$d" "$dst/"
done
echo "compact-results: $count finished trials copied to $dst"
