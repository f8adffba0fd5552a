#!/usr/bin/env bash
# A small campaign submitted with `cartpole campaign --slurm --array 4` to a real one-node Slurm
# cluster (run under with_test_cluster.sh): the array's four shards and the dependent merge job
# finish, and the merged summary equals a one-process run of the same campaign.
# Usage: with_test_cluster.sh campaign_on_slurm_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
campaign=$(realpath tests/data/campaigns/grid_and_draws.yaml)
readonly JOB_TIMEOUT=240  # s for every job to leave the queue
rm -rf "$work"
mkdir -p "$work"
"$cartpole" campaign "$campaign" --out "$work/local" --workers 2 --keep-telemetry none --quiet
"$cartpole" campaign "$campaign" --out "$work/cluster" --slurm --array 4 --keep-telemetry none | tee "$work/submit.txt"
grep -q "^submitted  array job" "$work/submit.txt"
deadline=$((SECONDS + JOB_TIMEOUT))
while [ -n "$(squeue -h -o %i)" ]; do
  [ $SECONDS -lt $deadline ] || { squeue; echo "FAIL: jobs still queued after ${JOB_TIMEOUT}s"; exit 1; }
  sleep 0.5
done
for k in 1 2 3 4; do
  [ -f "$work/cluster/shards/$k/campaign.sqlite" ] || { cat "$work/cluster/slurm/shard_$k.log" 2>/dev/null; echo "FAIL: shard $k wrote no database"; exit 1; }
done
[ -f "$work/cluster/summary.json" ] || { cat "$work/cluster/slurm/merge.log" 2>/dev/null; echo "FAIL: the merge job wrote no summary"; exit 1; }
if ! cmp "$work/local/summary.json" "$work/cluster/summary.json"; then
  diff "$work/local/summary.json" "$work/cluster/summary.json" | head -20
  echo "FAIL: the campaign merged on Slurm differs from the one-process run"
  exit 1
fi
echo "PASSED: 4 array tasks + merge on Slurm = one process"

# The same campaign into a directory whose name sbatch and a shell would both read as code or
# patterns: the logs land at their literal paths (sbatch read "%%" as % and the quoted value as
# one path), nothing hostile runs, and the merge equals one process.
hostile="$work/out dir %j %a 100% 'q' \"d\" \$(touch $work/PWNED_1) \`touch $work/PWNED_2\`; touch $work/PWNED_3 #x"
"$cartpole" campaign "$campaign" --out "$hostile" --slurm --array 2 --keep-telemetry none | tee "$work/hostile_submit.txt"
grep -q "^submitted  array job" "$work/hostile_submit.txt"
deadline=$((SECONDS + JOB_TIMEOUT))
while [ -n "$(squeue -h -o %i)" ]; do
  [ $SECONDS -lt $deadline ] || { squeue; echo "FAIL: jobs still queued after ${JOB_TIMEOUT}s"; exit 1; }
  sleep 0.5
done
for log in shard_1.log shard_2.log merge.log; do
  [ -f "$hostile/slurm/$log" ] || { find "$work" -name '*.log'; echo "FAIL: no $log at its literal path"; exit 1; }
done
if compgen -G "$work/PWNED*" > /dev/null || [ -d "$work/PWNED_1)" ]; then echo "FAIL: a hostile name was executed"; exit 1; fi
cmp "$work/local/summary.json" "$hostile/summary.json" ||
  { cat "$hostile/slurm/merge.log"; echo "FAIL: the hostile-named campaign on Slurm differs from one process"; exit 1; }
echo "PASSED: a hostile output directory on Slurm: logs at their literal paths, nothing executed, merge = one process"
