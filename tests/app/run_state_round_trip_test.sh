#!/usr/bin/env bash
# `cartpole run --save-state-at T FILE` and `--from-state FILE` end to end: a run continued from a
# saved state writes exactly the rows t >= T of the uninterrupted run's telemetry.csv; run.json
# records both files; a fork with other gains runs; a damaged, truncated, foreign, other-version
# or non-fitting state file is exit 1 naming the file and what is wrong, with nothing written; a
# run that ends before T says the state was not saved.
# Usage: run_state_round_trip_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
lab=(scenarios/lab.yaml --set duration=6 --set "disturbances[0].windows=[[1.0, 3.0]]")

"$cartpole" run "${lab[@]}" --out "$work/full" --quiet --save-state-at 2.5 "$work/s25.json" \
  --save-state-at 4 "$work/s4.json" || fail "the run saving states failed"
for f in s25.json s4.json; do [ -s "$work/$f" ] || fail "$f not written"; done
grep -q '"saved"' "$work/full/run.json" || fail "run.json does not record the saved states"

for at in 2.5:s25 4:s4; do
  t=${at%%:*}; file=${at##*:}
  "$cartpole" run "${lab[@]}" --out "$work/from_$file" --quiet --from-state "$work/$file.json" \
    || fail "continuing from $file failed"
  awk -F, -v t="$t" 'NR == 1 || $1 + 0 >= t + 0' "$work/full/telemetry.csv" > "$work/expected_$file.csv"
  cmp -s "$work/expected_$file.csv" "$work/from_$file/telemetry.csv" \
    || fail "the run continued from $file differs from the uninterrupted run's rows t >= $t"
  grep -q '"continued_from"' "$work/from_$file/run.json" || fail "run.json does not record --from-state"
done

# A fork: other gains from the same state.
"$cartpole" run "${lab[@]}" --set controller.k3=9 --out "$work/fork" --quiet --from-state "$work/s25.json" \
  || fail "a fork with other gains failed"
if cmp -s "$work/fork/telemetry.csv" "$work/from_s25/telemetry.csv"; then fail "the fork with other gains ran the same"; fi

# Each refusal: exit 1, "error: " and the message; no run directory.
refused() {
  local name=$1 message=$2; shift 2
  local rc=0
  "$cartpole" run "$@" --out "$work/refused_$name" --quiet 2> "$work/err_$name" || rc=$?
  [ "$rc" -eq 1 ] || { cat "$work/err_$name"; fail "$name: exit $rc, expected 1"; }
  grep -qF -- "$message" "$work/err_$name" || { cat "$work/err_$name"; fail "$name: expected '$message'"; }
  [ ! -e "$work/refused_$name/telemetry.csv" ] || fail "$name: telemetry.csv written"
}
sed 's/"step": 2500/"step": 2501/' "$work/s25.json" > "$work/edited.json"
refused edited "$work/edited.json: damaged: its content does not match its content_sha256" "${lab[@]}" --from-state "$work/edited.json"
head -c 2000 "$work/s25.json" > "$work/truncated.json"
refused truncated "$work/truncated.json: not valid JSON" "${lab[@]}" --from-state "$work/truncated.json"
refused foreign "$work/full/metrics.json: not a cartpole run state" "${lab[@]}" --from-state "$work/full/metrics.json"
sed 's/"version": 1/"version": 7/' "$work/s25.json" > "$work/version.json"
refused version "a run state of format version 7; this cartpole reads version 1" "${lab[@]}" --from-state "$work/version.json"
refused engine "$work/s25.json: cannot continue from this state: plant state: saved from the 'bullet' engine, this plant is 'analytic'" \
  "${lab[@]}" --set plant.engine=analytic --from-state "$work/s25.json"
refused controller "$work/s25.json: cannot continue from this state: its controller had" \
  "${lab[@]}" --set "controller={type: lqr, rate_hz: 1000}" --from-state "$work/s25.json"
refused short "$work/s4.json: cannot continue from this state: it is at t = 4 s (step 4000), outside this run of 3 s" \
  "${lab[@]}" --set duration=3 --from-state "$work/s4.json"
refused save_before_start "--save-state-at 1: before t = 2.5 s, where the run continues from $work/s25.json" \
  "${lab[@]}" --from-state "$work/s25.json" --save-state-at 1 "$work/never.json"

# A run that falls before T: exit 3, and stderr says the state was not saved.
rc=0
"$cartpole" run scenarios/lqr_balance.yaml --set "controller={type: none, rate_hz: 1000}" --out "$work/falls" --quiet \
  --save-state-at 9 "$work/never.json" 2> "$work/err_falls" || rc=$?
[ "$rc" -eq 3 ] || fail "the falling run exited $rc, expected 3"
grep -q -- "--save-state-at 9 $work/never.json: not saved: the run ended at t = " "$work/err_falls" \
  || { cat "$work/err_falls"; fail "no word that the state was not saved"; }
[ ! -e "$work/never.json" ] || fail "a state was written for a time the run never reached"
echo "run state round trip: all checks passed"
