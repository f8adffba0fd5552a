#!/usr/bin/env bash
# `cartpole campaign --isolation process` through the command: a plugin that crashes (SIGSEGV)
# makes its run a `crashed` row naming the signal while the campaign completes (exit 0, as for any
# failed run) and its output, summary and report count it; SIGINT to the command stops its worker
# processes (none outlives it), exits 3, and the same command resumes and completes.
# Usage: campaign_isolation_test.sh CARTPOLE_BINARY PLUGIN_DIR WORK_DIR
set -euo pipefail
cartpole=$1
plugin=$2/libcrashes_when_told.so
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Under a sanitizer preset the workers' runtime would catch the SIGSEGV and exit 1 after its
# report: here the signal is left to the kernel, as in a plain build.
for variable in ASAN_OPTIONS TSAN_OPTIONS UBSAN_OPTIONS; do
  export "$variable=${!variable:+${!variable}:}handle_segv=0"
done

cat > "$work/scenario.yaml" <<YAML
model: $PWD/models/cartpole.urdf
plant: {engine: analytic, dt: 0.001}
initial_state: {theta: 0.05}
duration: 0.2
seed: 1
controller: {type: plugin, library: $plugin, crash: 0}
YAML
cat > "$work/crash.yaml" <<YAML
name: crashing_plugin
base: scenario.yaml
seed: 3
vary:
  - key: controller.crash
    values: [0, 1, 0, 0]
YAML
# No --isolation: a plugin controller makes it process.
"$cartpole" campaign "$work/crash.yaml" --out "$work/c" --workers 2 > "$work/c.txt" 2> "$work/c.err" ||
  { cat "$work/c.txt" "$work/c.err" >&2; fail "a campaign with a crashing run did not exit 0"; }
grep -qF "(shard 1/1, process workers)" "$work/c.txt" || { cat "$work/c.txt"; fail "not process workers"; }
grep -qF "crashed    1 runs now: their worker process died" "$work/c.txt" || { cat "$work/c.txt"; fail "no crashed line"; }
grep -qF "pass rate  0.75 (3 of 4 finished" "$work/c.txt" || { cat "$work/c.txt"; fail "the pass rate is not 3 of 4"; }
grep -qF '"crashed": 1' "$work/c/summary.json" || fail "summary.json does not count the crashed run"
"$cartpole" campaign report "$work/c" > /dev/null
grep -qF "crashed 1" "$work/c/report.html" || fail "the report's statuses do not count the crashed run"
grep -qF "Its worker process crashed" "$work/c/report.html" || fail "the report re-ran (or did not show) the crashed run"
"$cartpole" campaign show "$work/c" --run 1 > "$work/run1.yaml" 2> /dev/null
grep -q "crash: 1" "$work/run1.yaml" || fail "campaign show does not give the crashed run's scenario"
echo "ok: a SIGSEGV in a plugin is one crashed row; the campaign, its summary and its report go on and count it"

# OUT DURATION: in the background, $pid its process, $workers its worker processes. Runs long
# enough (24 runs of DURATION s) that the signal below finds it still running on an idle machine.
start_campaign() {
  "$cartpole" campaign tests/data/campaigns/grid_and_draws.yaml --out "$1" --set duration="$2" --workers 2 \
    --isolation process --quiet --no-report > "$1.txt" 2>&1 &
  pid=$!
  workers=""
  for _ in $(seq 600); do  # up to 30 s: a loaded machine starts processes slowly
    workers=$(children)
    [ -n "$workers" ] && break
    sleep 0.05
  done
  [ -n "$workers" ] || fail "no worker process appeared"
  for worker in $workers; do
    [ "$(tr '\0' ' ' < /proc/"$worker"/cmdline)" == "cartpole campaign-worker --parent $pid " ] ||
      fail "child $worker of the campaign is not a worker: $(tr '\0' ' ' < /proc/"$worker"/cmdline)"
  done
}
# Its worker processes: the processes whose parent it is (field 4 of /proc/PID/stat).
children() {
  local stat line fields
  for stat in /proc/[0-9]*/stat; do
    read -r line < "$stat" 2> /dev/null || continue
    read -ra fields <<< "${line##*) }"
    [ "${fields[1]}" == "$pid" ] && { stat=${stat#/proc/}; echo "${stat%/stat}"; }
  done
  return 0
}
# SIGINT to the command alone (the workers are in a process group of their own: it passes it on).
trap 'kill "$pid" 2> /dev/null || true' EXIT
start_campaign "$work/i" 40
# Interrupted once a run is committed (a sanitizer build takes seconds per run), so the rerun has
# something to resume from.
for _ in $(seq 1200); do
  python3 -c 'import sqlite3, sys
try:
    n = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True, timeout=1).execute("select count(*) from runs").fetchone()[0]
except sqlite3.Error:
    n = 0
sys.exit(0 if n > 0 else 1)' "$work/i/campaign.sqlite" 2> /dev/null && break
  sleep 0.05
done
kill -0 "$pid" 2> /dev/null || fail "the campaign ended before the SIGINT (make it longer)"
kill -INT "$pid"
set +e
wait "$pid"
code=$?
set -e
trap - EXIT
[ "$code" -eq 3 ] || { cat "$work/i.txt"; fail "an interrupted campaign exited $code, not 3"; }
grep -qF "interrupted (SIGINT): " "$work/i.txt" || { cat "$work/i.txt"; fail "no interrupted line"; }
for worker in $workers; do
  ! kill -0 "$worker" 2> /dev/null || fail "worker process $worker outlived its campaign"
done
"$cartpole" campaign tests/data/campaigns/grid_and_draws.yaml --out "$work/i" --set duration=40 --workers 2 \
  --isolation process > "$work/resumed.txt" --no-report
grep -qE "campaign   grid_and_draws: [0-9]+ runs now, [1-9][0-9]* already done" "$work/resumed.txt" ||
  { cat "$work/resumed.txt"; fail "the rerun did not resume"; }
grep -qF "of 24 finished" "$work/resumed.txt" || { cat "$work/resumed.txt"; fail "the rerun did not complete"; }
echo "ok: SIGINT stops the worker processes, exits 3, and the rerun completes the campaign"

# SIGKILL of the campaign: its workers die with it (PR_SET_PDEATHSIG), none is left running alone.
start_campaign "$work/k" 120
sleep 1  # the workers past their start (before it, their check of --parent ends them)
kill -0 "$pid" 2> /dev/null || fail "the campaign ended before the SIGKILL (make it longer)"
kill -KILL "$pid"
wait "$pid" 2> /dev/null || true
for _ in $(seq 600); do  # up to 30 s: a loaded machine starts processes slowly
  alive=""
  for worker in $workers; do kill -0 "$worker" 2> /dev/null && alive="$alive $worker"; done
  [ -z "$alive" ] && break
  sleep 0.05
done
[ -z "$alive" ] || fail "worker processes$alive outlived a SIGKILL of their campaign"
# What it committed is a database that reads (every row checked on opening).
"$cartpole" campaign show "$work/k" --run 0 > /dev/null || fail "the database of a killed campaign does not read"
echo "ok: SIGKILL of the campaign ends its worker processes too, and leaves a database that reads"
