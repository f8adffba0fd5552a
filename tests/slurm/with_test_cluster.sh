#!/usr/bin/env bash
# Runs a command against a one-node Slurm cluster started for it (scripts/slurm_test_cluster.sh)
# with SLURM_CONF exported, and always stops the daemons it started. Exits 77 (CTest's skip code)
# with "SKIPPED: <reason>" when the cluster cannot start here; otherwise with the command's code.
# Usage: with_test_cluster.sh COMMAND [ARGS...]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cluster_script=$here/../../scripts/slurm_test_cluster.sh
dir=$(mktemp -d "${TMPDIR:-/tmp}/slurm-campaign.XXXXXX")
chmod 0711 "$dir"   # munged wants every directory above its socket searchable by all
cluster=$dir/cluster
started=0
finish() {
  local rc=$?
  trap - EXIT INT TERM
  [ $started -eq 1 ] && { "$cluster_script" stop "$cluster" || rc=1; }
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for f in "$cluster"/slurmctld.log "$cluster"/slurmd.log; do
      [ -f "$f" ] && { echo "--- last lines of $f"; tail -n 15 "$f"; }
    done
  fi
  rm -rf "$dir"
  exit $rc
}
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
if ! env_line=$("$cluster_script" start "$cluster" 2>"$dir/start.err"); then
  start_rc=$?
  cat "$dir/start.err"
  reason=$(sed -n 's/^slurm_test_cluster: cannot start: //p' "$dir/start.err" | tail -n 1)
  [ $start_rc -eq 77 ] && { echo "SKIPPED: ${reason:-the Slurm test cluster did not start}"; exit 77; }
  echo "FAIL: the Slurm test cluster did not start (exit $start_rc)"
  exit 1
fi
started=1
eval "$env_line"
export SLURM_CONF
"$@"
