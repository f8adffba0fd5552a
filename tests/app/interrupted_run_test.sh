#!/usr/bin/env bash
# SIGTERM and SIGINT during `cartpole run`: exit 3, every output written, status interrupted, no
# temporary file left; and a second run into the same directory while the first writes is refused.
# Usage: interrupted_run_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
for signal in TERM INT; do
  out=$work/run_$signal
  "$cartpole" run scenarios/paper_case2.yaml --set duration=600 --out "$out" --quiet 2> "$work/err_$signal" &
  pid=$!
  sleep 1
  # While it runs, the directory is taken.
  if "$cartpole" run scenarios/lqr_balance.yaml --out "$out" --quiet 2> "$work/second_$signal"; then
    echo "FAIL: a second run into $out was not refused"; exit 1
  fi
  grep -q "another cartpole process (pid $pid) is writing this directory" "$work/second_$signal" \
    || { cat "$work/second_$signal"; echo "FAIL: wrong refusal"; exit 1; }
  kill -"$signal" "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq 3 ] || { cat "$work/err_$signal"; echo "FAIL: SIG$signal gave exit $rc, expected 3"; exit 1; }
  grep -q '"status": "interrupted"' "$out/metrics.json" || { echo "FAIL: metrics.json does not say interrupted"; exit 1; }
  for f in telemetry.csv metrics.json run.json scenario.yaml; do
    [ -s "$out/$f" ] || { echo "FAIL: $out/$f missing"; exit 1; }
  done
  if find "$out" -name '*.tmp*' | grep -q .; then echo "FAIL: temporary files left: $(find "$out" -name '*.tmp*')"; exit 1; fi
done
echo "ok: SIGTERM and SIGINT end the run with exit 3 and complete outputs; a concurrent writer is refused"
