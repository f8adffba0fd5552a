#!/usr/bin/env bash
# Brings up a real one-node Slurm cluster (scripts/slurm_test_cluster.sh) in a temporary
# directory, runs a 4-task job array and a job that depends on it (afterok) and merges the
# array's outputs, waits for the queue to empty, checks every job COMPLETED and every file, and
# always stops the cluster. Exits 77 (CTest's SKIP_RETURN_CODE) with "SKIPPED: <reason>" when the
# cluster cannot be brought up here (not root, Slurm or munge not installed, a daemon failing);
# with SLURM_TEST_REQUIRED=1 that is a failure instead.
# Usage: bash tests/slurm/slurm_test_cluster_test.sh
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cluster_script=$here/../../scripts/slurm_test_cluster.sh
readonly JOB_TIMEOUT=120   # seconds for all jobs to leave the queue

t0=$SECONDS
dir=$(mktemp -d "${TMPDIR:-/tmp}/slurm-test.XXXXXX")
chmod 0711 "$dir"   # munged wants every directory above its socket searchable by all
cluster=$dir/cluster
jobs=$dir/jobs

finish() {
  local rc=$?
  trap - EXIT INT TERM
  if [ $need_stop -eq 1 ] && [ -f "$cluster/pids" ]; then
    "$cluster_script" stop "$cluster" || { echo "FAIL: stopping the cluster"; rc=1; }
  fi
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    local f
    for f in "$cluster"/slurmctld.log "$cluster"/slurmd.log "$cluster"/munged.stderr; do
      [ -f "$f" ] && { echo "--- last lines of $f"; tail -n 15 "$f"; }
    done
    echo "(kept $dir for inspection)"
  else
    rm -rf "$dir"
  fi
  exit $rc
}
need_stop=0
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() {
  echo "FAIL: $*"
  exit 1
}

# --- start ---------------------------------------------------------------------------------
start_rc=0
need_stop=1   # until start has returned: interrupted half-way, it has stopped nothing
env_line=$("$cluster_script" start "$cluster" 2>"$dir/start.err") || start_rc=$?
if [ $start_rc -ne 0 ]; then
  need_stop=0   # a failing start stops what it had started
  cat "$dir/start.err"
  reason=$(sed -n 's/^slurm_test_cluster: cannot start: //p' "$dir/start.err" | tail -n 1)
  if [ $start_rc -eq 77 ] && [ "${SLURM_TEST_REQUIRED:-0}" != 1 ]; then
    echo "SKIPPED: ${reason:-cluster did not start}"
    exit 77
  fi
  fail "cluster did not start (exit $start_rc): ${reason:-see above}"
fi
cat "$dir/start.err"
eval "$env_line"
[ "${SLURM_CONF:-}" = "$cluster/slurm.conf" ] || fail "start printed '$env_line'"
t_started=$SECONDS
echo "cluster started in $((t_started - t0))s"

# --- jobs ----------------------------------------------------------------------------------
mkdir "$jobs"
array_id=$(sbatch --parsable --job-name=array --chdir="$jobs" --output="$jobs/slurm-%A_%a.out" \
  --array=0-3 --wrap "echo \$SLURM_ARRAY_TASK_ID > $jobs/out_\$SLURM_ARRAY_TASK_ID") \
  || fail "sbatch of the array failed"
array_id=${array_id%%;*}
merge_id=$(sbatch --parsable --job-name=merge --chdir="$jobs" --output="$jobs/slurm-%j.out" \
  --dependency=afterok:"$array_id" \
  --wrap "cat $jobs/out_0 $jobs/out_1 $jobs/out_2 $jobs/out_3 > $jobs/merged") \
  || fail "sbatch of the merge job failed"
merge_id=${merge_id%%;*}
echo "submitted array job $array_id (tasks 0-3) and merge job $merge_id (afterok:$array_id)"

deadline=$((SECONDS + JOB_TIMEOUT))
while :; do
  queue=$(squeue -h -o '%i %T %r') || fail "squeue failed"
  [ -z "$queue" ] && break
  [ $SECONDS -lt $deadline ] || { echo "$queue"; fail "jobs still queued after ${JOB_TIMEOUT}s"; }
  sleep 0.5
done
echo "queue empty after $((SECONDS - t_started))s"

# --- checks --------------------------------------------------------------------------------
# Finished jobs stay known to slurmctld for MinJobAge (300 s by default): every record of the
# array (one per task) and the merge job must say COMPLETED with exit code 0:0.
states=$(scontrol -o show job "$array_id" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' ')
[ "$states" = " 4 JobState=COMPLETED" ] || fail "array job $array_id states: $states"
merge=$(scontrol -o show job "$merge_id")
case $merge in
  *JobState=COMPLETED*ExitCode=0:0*) ;;
  *) fail "merge job $merge_id: $merge" ;;
esac
for i in 0 1 2 3; do
  [ "$(cat "$jobs/out_$i" 2>/dev/null)" = "$i" ] || fail "out_$i: '$(cat "$jobs/out_$i" 2>/dev/null)'"
done
[ "$(cat "$jobs/merged")" = "$(printf '0\n1\n2\n3')" ] || fail "merged: '$(cat "$jobs/merged")'"
echo "4 array outputs and the merged file are right"
echo "PASSED: slurm test cluster ($((SECONDS - t0))s before stop)"
