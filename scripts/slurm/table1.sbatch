#!/usr/bin/env bash
# Table I on a Slurm cluster: one array task per shard of the trials, then one
# job that tabulates them once every shard has succeeded.
#
# Submit (from the repository, or anywhere with FVP_EXPERIMENT set):
#   scripts/slurm/table1.sbatch SHARDS [fvp-experiment options]
#   scripts/slurm/table1.sbatch 16 --preset paper -o /shared/results-paper
# prints the two job ids ("ARRAY TABLE") on stdout. The results folder must be
# on a filesystem every node sees; trial folders appear whole and each trial
# runs under a lock, so re-submitting, or running two shards by mistake, never
# runs a trial twice. A failed trial fails its task and cancels the table job:
# submit again to run what is missing (finished trials are skipped).
#
# Environment: FVP_EXPERIMENT, the fvp-experiment to run (default: this
# repository's build/release/tools/fvp-experiment, else the one on PATH);
# FVP_SBATCH_OPTIONS, more sbatch options for both jobs (word-split, e.g.
# "--partition=cpu --time=2:00:00 --cpus-per-task=4"); sbatch's own input
# variables (SBATCH_PARTITION, SBATCH_TIMELIMIT, ...) work too.
#
# Run by sbatch, this file is the job: an array task runs shard
# (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) of SLURM_ARRAY_TASK_COUNT, any
# other job runs fvp-experiment with the options as given (the table job adds
# --tabulate). One trial per allocated CPU: --jobs is the task's CPU count.
#SBATCH --job-name=fvp-table1
#SBATCH --cpus-per-task=2
set -euo pipefail

usage() {
  echo "usage: table1.sbatch SHARDS [fvp-experiment options]  (SHARDS a positive integer)" >&2
  exit 2
}

submit() {
  local shards=$1
  shift
  [[ $shards =~ ^[1-9][0-9]*$ ]] || usage
  command -v sbatch >/dev/null || { echo "table1.sbatch: sbatch not found (not a Slurm submit host?)" >&2; exit 1; }
  if [ -z "${FVP_EXPERIMENT:-}" ]; then
    local built
    built="$(cd "$(dirname "$0")/../.." && pwd)/build/release/tools/fvp-experiment"
    if [ -x "$built" ]; then FVP_EXPERIMENT=$built; else FVP_EXPERIMENT=$(command -v fvp-experiment || true); fi
  fi
  [ -x "${FVP_EXPERIMENT:-}" ] || { echo "table1.sbatch: no fvp-experiment (build it, or set FVP_EXPERIMENT)" >&2; exit 1; }
  export FVP_EXPERIMENT
  local extra=()
  read -r -a extra <<<"${FVP_SBATCH_OPTIONS:-}"
  local array table
  array=$(sbatch --parsable "${extra[@]}" --array="0-$((shards - 1))" \
    --output=fvp-table1-%A_%a.out "$0" "$@")
  array=${array%%;*}  # "id;cluster" on multi-cluster sites
  table=$(sbatch --parsable "${extra[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
    --job-name=fvp-table1-tabulate --output=fvp-table1-%j.out "$0" "$@" --tabulate)
  table=${table%%;*}
  echo "table1.sbatch: shards in array job $array ($shards tasks), table in job $table after them" >&2
  echo "$array $table"
}

run_job() {
  local experiment=${FVP_EXPERIMENT:-fvp-experiment}
  local jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")  # before "$@": an explicit --jobs wins
  if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    local index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
    exec "$experiment" "${jobs[@]}" "$@" --shard "$index/$SLURM_ARRAY_TASK_COUNT"
  fi
  exec "$experiment" "${jobs[@]}" "$@"
}

[ $# -ge 1 ] || usage
if [[ $1 != -* ]]; then submit "$@"; else run_job "$@"; fi
