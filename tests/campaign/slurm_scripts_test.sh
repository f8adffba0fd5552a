#!/usr/bin/env bash
# The batch scripts `cartpole campaign --slurm --dry-run` writes, run by hand as Slurm would run
# them (array tasks in a scrambled order, then the merge): the merged result equals a one-process
# run of the same campaign. (tests/slurm/ runs the same on a real one-node Slurm cluster.)
# Usage: slurm_scripts_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
campaign=tests/data/campaigns/grid_and_draws.yaml
rm -rf "$work"
mkdir -p "$work"
"$cartpole" campaign "$campaign" --out "$work/local" --workers 2 --keep-telemetry none --quiet
# The shards run process workers (--isolation reaches their command), the local run threads.
"$cartpole" campaign "$campaign" --out "$work/cluster" --slurm --array 3 --keep-telemetry none --isolation process \
  --dry-run > "$work/dry_run.txt"
grep -q "submit with: jobid=\$(sbatch --parsable" "$work/dry_run.txt"
grep -q -- "--keep-telemetry none --isolation process --quiet" "$work/cluster/slurm/shards.sbatch" ||
  { cat "$work/cluster/slurm/shards.sbatch" >&2; echo "FAIL: the shards' command has no --isolation process" >&2; exit 1; }
for task in 3 1 2; do
  SLURM_ARRAY_TASK_ID=$task bash "$work/cluster/slurm/shards.sbatch"
done
bash "$work/cluster/slurm/merge.sbatch" > "$work/merge.txt"
if ! cmp "$work/local/summary.json" "$work/cluster/summary.json"; then
  diff "$work/local/summary.json" "$work/cluster/summary.json" | head -20
  echo "FAIL: the merged shards differ from the one-process run" >&2
  exit 1
fi
echo "ok: 3 shards of process workers merged = one process of worker threads ($(grep -c '"run"' "$work/local/summary.json") worst-run entries compared)"

# A shard left out of the merge: the merged results are partial and say so (exit 3), naming the
# first run missing.
shards=("$work"/cluster/shards/*)
set +e
"$cartpole" campaign merge --out "$work/partial" "${shards[0]}" "${shards[1]}" > "$work/partial.txt" 2>&1
code=$?
set -e
if [ "$code" -ne 3 ] || ! grep -q "incomplete: 32 of 48 rows (the first run missing is 2): a shard is missing" "$work/partial.txt"; then
  cat "$work/partial.txt" >&2
  echo "FAIL: merging 2 of 3 shards exited $code without the incompleteness message" >&2
  exit 1
fi
echo "ok: a merge missing a shard exits 3 and says which run is missing"
