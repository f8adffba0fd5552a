#!/usr/bin/env bash
# SIGINT and SIGTERM during `cartpole identify`: the fit stops after the current Ceres iteration,
# exit 3 with the reason, and no output directory.
# Usage: interrupted_identify_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# 20 s of log: the fit takes seconds (3 s of it would end within the test's 1 s wait).
"$cartpole" run tests/data/identify/simulated_rig.yaml --quiet --set duration=20 --out "$work/rig"
for signal in INT TERM; do
  out=$work/fit_$signal
  # The default parameters with the delay searched: seconds of work.
  "$cartpole" identify --model models/cartpole.urdf --log "$work/rig" --fit input.delay --fit cart.mass --fit pole.com \
    --fit pole.inertia --fit cart.damping --fit cart.friction --out "$out" 2> "$work/err_$signal" &
  pid=$!
  sleep 1
  kill -"$signal" "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq 3 ] || { cat "$work/err_$signal"; echo "FAIL: SIG$signal gave exit $rc, expected 3"; exit 1; }
  grep -q "interrupted (SIG$signal): identify: stopped during the fit: nothing was written" "$work/err_$signal" \
    || { cat "$work/err_$signal"; echo "FAIL: wrong message"; exit 1; }
  [ ! -e "$out" ] || { echo "FAIL: $out was written"; exit 1; }
done
echo "ok"
