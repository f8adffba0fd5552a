#!/usr/bin/env bash
# SIGTERM and SIGINT during `cartpole run`: exit 3, every output written, status interrupted, no
# temporary file left; and a second run into the same directory while the first writes is refused.
# Then the same during the video (run --video, and render): exit 3, the run's outputs complete,
# no video and no temporary file; and a second signal ends the process at once.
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

# Waits (up to 20 s) for a file matching the glob to appear; the video's temporary file means
# encoding has started.
wait_for() {
  for _ in $(seq 400); do
    compgen -G "$1" > /dev/null && return 0
    sleep 0.05
  done
  echo "FAIL: $1 never appeared"; exit 1
}
no_video_left() {
  if compgen -G "$1/video.mp4*" > /dev/null; then echo "FAIL: $2 left $(ls "$1"/video.mp4*)"; exit 1; fi
}

# interrupt_encoding SIGNAL PID STDERR_FILE WHAT: once PID's video has a temporary file, send
# SIGNAL; PID must exit 3 and leave no video (nor temporary) in $out.
interrupt_encoding() {
  wait_for "$out/video.mp4.partial-*"
  kill -"$1" "$2"
  local rc=0
  wait "$2" || rc=$?
  [ "$rc" -eq 3 ] || { cat "$3"; echo "FAIL: SIG$1 $4 gave exit $rc, expected 3"; exit 1; }
  no_video_left "$out" "SIG$1 $4"
}

out=$work/video_run
# Two render threads here (each with its own OSMesa context), one in the render below: both paths.
"$cartpole" run scenarios/paper_case2.yaml --out "$out" --video --threads 2 --quiet 2> "$work/err_video" &
interrupt_encoding TERM $! "$work/err_video" "while encoding"
grep -q "interrupted (SIGTERM): $out/video.mp4: interrupted at frame" "$work/err_video" \
  || { cat "$work/err_video"; echo "FAIL: no interruption message"; exit 1; }
grep -q '"status": "completed"' "$out/metrics.json" || { echo "FAIL: the run itself should have completed"; exit 1; }

"$cartpole" render "$out" --threads 1 2> "$work/err_render" > /dev/null &
interrupt_encoding INT $! "$work/err_render" "during render"

# Two signals: the second one is not waited on.
out=$work/run_twice
"$cartpole" run scenarios/paper_case2.yaml --set duration=600 --out "$out" --quiet 2> "$work/err_twice" &
pid=$!
sleep 1
kill -INT "$pid"; kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 3 ] || [ "$rc" -eq 130 ] || { echo "FAIL: two SIGINTs gave exit $rc, expected 130 (or 3 if the run had ended)"; exit 1; }

echo "ok: SIGTERM and SIGINT end the run, its video and a render with exit 3, complete outputs and no temporary file; a concurrent writer is refused; a second signal ends at once"
