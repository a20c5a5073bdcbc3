#!/usr/bin/env bash
# Table I on a real (single-node) Slurm cluster: scripts/slurm/local-cluster.sh
# starts one, scripts/slurm/table1.sbatch submits a tiny experiment (2 variants
# x 3 topologies, short budget, --compute-time fixed) as an array of 3 shards
# and a dependent table job, and the table must equal, byte for byte, the one
# of a plain local run of the same trials. Skipped (exit 77, reason printed)
# when this machine cannot run the cluster, e.g. without root.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"
SLURM=$SOURCE/scripts/slurm
EXPERIMENT=$TOOLS/fvp-experiment

# Usage errors exit 2, before anything runs.
set +e
for bad in 3/3 -1/2 a/b 0/0 1/0 1/2x; do
  "$EXPERIMENT" --shard "$bad" -o "$WORK/x" >/dev/null 2>&1
  [ $? -eq 2 ] || fail "--shard $bad must exit 2"
done
"$SLURM/table1.sbatch" 0 --preset quick -o "$WORK/x" >/dev/null 2>&1; [ $? -eq 2 ] || fail "0 shards must exit 2"
"$SLURM/local-cluster.sh" start >/dev/null 2>&1; [ $? -eq 2 ] || fail "local-cluster.sh without DIR must exit 2"
set -e
[ ! -e "$WORK/x" ] || fail "a usage error wrote $WORK/x"

# As an array task (--array=4-6), the script runs the shard of its place in the
# array; as another job, the options as given.
job=$(SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 \
  FVP_EXPERIMENT=echo "$SLURM/table1.sbatch" --preset quick -o R)
[ "$job" = "--jobs 2 --preset quick -o R --shard 1/3" ] || fail "array task ran '$job'"
job=$(env -u SLURM_ARRAY_TASK_ID -u SLURM_CPUS_PER_TASK FVP_EXPERIMENT=echo \
  "$SLURM/table1.sbatch" --preset quick --tabulate)
[ "$job" = "--jobs 1 --preset quick --tabulate" ] || fail "table job ran '$job'"

chmod 755 "$WORK"  # munged wants its socket's folders searchable by all
cluster=$WORK/cluster
trap '"$SLURM/local-cluster.sh" stop "$cluster" 2>/dev/null || true; rm -rf "$WORK"' EXIT
set +e
"$SLURM/local-cluster.sh" start "$cluster" 2>"$WORK/start.log"
status=$?
set -e
if [ $status -eq 3 ]; then
  echo "SKIPPED: $(cat "$WORK/start.log")"
  exit 77
fi
[ $status -eq 0 ] || { cat "$WORK/start.log" >&2; fail "local cluster did not start"; }
export SLURM_CONF=$cluster/slurm.conf

trials=(--preset quick --methods fvp,rs --budget 8 --compute-time fixed)
cd "$WORK"  # the jobs' working folder: their -o and Slurm's output files
read -r array table < <(FVP_EXPERIMENT=$EXPERIMENT FVP_SBATCH_OPTIONS=--cpus-per-task=1 \
  "$SLURM/table1.sbatch" 3 "${trials[@]}" -o "$WORK/on-slurm")
echo "array job $array, table job $table"
# Meanwhile, the same trials in one plain local run.
"$EXPERIMENT" "${trials[@]}" -o "$WORK/local" --jobs 1 >/dev/null 2>"$WORK/local.log" ||
  { cat "$WORK/local.log" >&2; fail "local run"; }

# Wait for the table job (it runs after the three shards).
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$table" 2>/dev/null)" ] && break
  sleep 1
done
state=$(scontrol show job "$table" | grep -o 'JobState=[A-Z_]*')
shards=$(scontrol show job "$array" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' ')
echo "shards: $shards; table: $state"
[ "$state" = JobState=COMPLETED ] || { tail -n 5 fvp-table1-*.out >&2; fail "table job: $state"; }

for f in table.md table.csv trials.csv; do
  cmp "$WORK/local/$f" "$WORK/on-slurm/$f" || { diff "$WORK/local/$f" "$WORK/on-slurm/$f" >&2; fail "$f differs"; }
done
rows=$(($(wc -l <"$WORK/on-slurm/trials.csv") - 1))
[ "$rows" -eq 6 ] || fail "trials.csv has $rows trials, not 6"
# Shard I ran the trials at places I and I + 3 of the plan (scenes outermost,
# then fvp before rs), and only those.
expected=("fvp spindle-00,rs central-leader-00" "fvp bi-axis-00,rs spindle-00"
  "fvp central-leader-00,rs bi-axis-00")
for i in 0 1 2; do
  ran=$(grep -oE '(fvp|rs) (spindle|central-leader|bi-axis)-00' "fvp-table1-${array}_$i.out" |
    sort -u | paste -sd, -)
  [ "$ran" = "${expected[$i]}" ] || fail "shard $i ran '$ran', not '${expected[$i]}'"
done
cat "$WORK/on-slurm/table.md"
echo "slurm_table1: ok"
