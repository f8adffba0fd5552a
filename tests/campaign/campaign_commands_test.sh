#!/usr/bin/env bash
# The campaign commands on databases and directories they must not trust or must not destroy:
# a damaged database is refused by every reading command (exit 1, naming the database, the row
# and the fault); `campaign report --out` never overwrites an input; `merge --out` never names a
# shard; a run and a campaign never share a directory.
# Usage: campaign_commands_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
campaign=tests/data/campaigns/grid_and_draws.yaml
rm -rf "$work"
mkdir -p "$work"
"$cartpole" campaign "$campaign" --out "$work/c" --workers 2 --keep-telemetry none --quiet --no-report

# expect_error CODE TEXT COMMAND...: the command exits CODE and its stderr holds "error: " and TEXT.
expect_error() {
  local code=$1 text=$2
  shift 2
  set +e
  "$@" > "$work/out.txt" 2> "$work/err.txt"
  local got=$?
  set -e
  if [ "$got" -ne "$code" ] || ! grep -qF "error: " "$work/err.txt" || ! grep -qF -- "$text" "$work/err.txt"; then
    echo "FAIL: $* exited $got (expected $code with '$text'):" >&2
    cat "$work/err.txt" >&2
    exit 1
  fi
}

# A damaged row (an unknown status), for every reading use.
cp -r "$work/c" "$work/d"
python3 - "$work/d/campaign.sqlite" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
db.execute("UPDATE runs SET status = 'flew' WHERE run_index = 7 AND configuration = 'base'")
db.commit()
PY
fault="$work/d/campaign.sqlite: run 7 (base): unknown status 'flew'"
expect_error 1 "$fault" "$cartpole" campaign report "$work/d" --no-video
expect_error 1 "$fault" "$cartpole" campaign show "$work/d" --run 1
expect_error 1 "$fault" "$cartpole" campaign merge --out "$work/m" "$work/c" "$work/d"
expect_error 1 "$fault" "$cartpole" campaign "$campaign" --out "$work/d" --quiet
[ ! -e "$work/m/campaign.sqlite" ] || { echo "FAIL: a refused merge left a database" >&2; exit 1; }
echo "ok: report, show, merge and resume refuse a damaged row, naming it"

# show --compare of a campaign without compare: refused, not the base labelled as compare.
sed -e "s|^base: .*|base: $PWD/tests/data/campaigns/short_lqr_scenario.yaml|" -e '/^compare:/,$d' "$campaign" > "$work/no_compare.yaml"
"$cartpole" campaign "$work/no_compare.yaml" --out "$work/n" --workers 2 --keep-telemetry none --quiet --no-report
expect_error 1 "$work/no_compare.yaml: campaign 'grid_and_draws' has no compare configuration, so run 0 has no compare run to show" \
  "$cartpole" campaign show "$work/n" --run 0 --compare
echo "ok: show --compare without compare is refused"

# campaign report --out naming the database, under another spelling or through a link.
cp "$work/c/campaign.sqlite" "$work/database_before"
ln -s "$work/c/campaign.sqlite" "$work/link.html"
for out in "$work/c/campaign.sqlite" "$work/c/../c/campaign.sqlite" "$work/link.html"; do
  expect_error 1 "--out $out: is the campaign's own campaign.sqlite ($work/c/campaign.sqlite); a report never overwrites its inputs" \
    "$cartpole" campaign report "$work/c" --out "$out" --no-video
done
expect_error 1 "is the campaign file" "$cartpole" campaign report "$work/c" --out "$campaign" --no-video
cmp "$work/c/campaign.sqlite" "$work/database_before"
echo "ok: campaign report --out refuses the campaign's database and campaign file"

# merge --out naming one of its shards.
expect_error 1 "--out $work/c/../c: is the shard directory $work/c; a merge never rewrites one of its inputs" \
  "$cartpole" campaign merge --out "$work/c/../c" "$work/c"
cmp "$work/c/campaign.sqlite" "$work/database_before"
echo "ok: merge --out naming its shard is refused"

# A run and a campaign in one directory.
expect_error 1 "--out $work/c: holds a cartpole campaign (campaign.sqlite); a run's files would mix with it" \
  "$cartpole" run tests/data/campaigns/short_lqr_scenario.yaml --out "$work/c"
"$cartpole" run tests/data/campaigns/short_lqr_scenario.yaml --out "$work/run" --quiet
expect_error 1 "--out $work/run: holds the outputs of a cartpole run (run.json); a campaign's files would mix with them" \
  "$cartpole" campaign "$campaign" --out "$work/run" --quiet
expect_error 1 "--out $work/run: holds the outputs of a cartpole run (run.json)" \
  "$cartpole" campaign "$campaign" --out "$work/run" --slurm --dry-run
[ ! -e "$work/run/campaign.sqlite" ] && [ ! -e "$work/run/slurm" ] || { echo "FAIL: a campaign wrote into a run directory" >&2; exit 1; }
echo "ok: a run and a campaign never share a directory"

# --set overrides the base for every run, is part of the campaign's identity (a resume needs the
# same --set; show prints the runs with it) and reaches the Slurm scripts quoted.
"$cartpole" campaign "$campaign" --out "$work/set" --set duration=0.5 --set "sensors.x.noise_std=1e-4" \
  --workers 2 --keep-telemetry none --quiet --no-report
"$cartpole" campaign show "$work/set" --run 3 > "$work/set_run3.yaml"
grep -qx "duration: 0.5" "$work/set_run3.yaml" || { echo "FAIL: campaign show lost --set duration" >&2; exit 1; }
grep -q "noise_std: 1e-04" "$work/set_run3.yaml" || { echo "FAIL: campaign show lost --set sensors.x.noise_std" >&2; exit 1; }
# The shown run reproduces its row: same metrics as the database records.
"$cartpole" run "$work/set_run3.yaml" --out "$work/set_run3" --quiet || true
python3 - "$work/set/campaign.sqlite" "$work/set_run3/metrics.json" <<'PY'
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
cursor = db.execute("SELECT * FROM runs WHERE run_index = 3 AND configuration = 'base'")
row = dict(zip([d[0] for d in cursor.description], cursor.fetchone()))
rerun = json.load(open(sys.argv[2]))["metrics"]
compared = 0
for column, value in row.items():
    if column.startswith("metric.") and value is not None:
        compared += 1
        if rerun[column[len("metric."):]] != value:
            sys.exit(f"FAIL: run 3 {column}: {value} in the database, {rerun[column[7:]]} rerun from campaign show")
if compared < 5:
    sys.exit(f"FAIL: only {compared} metrics compared")
PY
"$cartpole" campaign "$campaign" --out "$work/set" --set duration=0.5 --set "sensors.x.noise_std=1e-4" --no-report \
  > "$work/resume.txt"
grep -q "0 runs now, 48 already done" "$work/resume.txt" || { echo "FAIL: the same --set did not resume" >&2; cat "$work/resume.txt" >&2; exit 1; }
expect_error 1 "holds another campaign ('grid_and_draws', from $PWD/$campaign with --set duration=0.5 --set sensors.x.noise_std=1e-4 (now --set duration=0.6))" \
  "$cartpole" campaign "$campaign" --out "$work/set" --set duration=0.6 --quiet
expect_error 1 "(now no --set)" "$cartpole" campaign "$campaign" --out "$work/set" --quiet
"$cartpole" campaign "$campaign" --out "$work/set_slurm" --set "name=it's mine" --slurm --dry-run > /dev/null
grep -qF -- "--set 'name=it'\''s mine' --out" "$work/set_slurm/slurm/shards.sbatch" ||
  { echo "FAIL: the shard script does not carry --set quoted" >&2; cat "$work/set_slurm/slurm/shards.sbatch" >&2; exit 1; }
echo "ok: campaign --set is applied to every run, identifies the campaign and reaches Slurm quoted"

# A search axis (issue 22): one line per point, `campaign show` gives a probe its recorded value,
# a bracket that does not bracket is recorded and ends the command with exit 1, naming the results.
search=tests/data/campaigns/search_gain_lqr.yaml
"$cartpole" campaign "$search" --out "$work/search" --set plant.engine=analytic --set duration=4 --workers 2 \
  --no-report > "$work/search.txt"
grep -qF "search     point 1 (initial_state.theta = 0.1): actuator.gain boundary 0.28515625 (0.28125 .. 0.2890625, passes above), 10 runs" \
  "$work/search.txt" || { echo "FAIL: no search line for point 1" >&2; cat "$work/search.txt" >&2; exit 1; }
"$cartpole" campaign report "$work/search" --no-video > /dev/null
for text in "<h2>Boundary search</h2>" "<td class=\"num\">0.28515625</td>" "actuator.gain (search)" "initial_state.theta (grid)"; do
  grep -qF "$text" "$work/search/report.html" || { echo "FAIL: the search report has no '$text'" >&2; exit 1; }
done
"$cartpole" campaign show "$work/search" --run 5 > "$work/probe.yaml"
grep -qE "gain: 0.375$" "$work/probe.yaml" || { echo "FAIL: campaign show --run 5 is not the probe at 0.375" >&2; exit 1; }
expect_error 1 "search of 'actuator.gain', point 0 (initial_state.theta = 0.05): both ends pass (0: completed; 1: completed)" \
  "$cartpole" campaign "$search" --out "$work/search_short" --set plant.engine=analytic --set duration=0.01 --quiet
expect_error 1 "run 7 is a probe of the search of 'actuator.gain' that has not run" \
  "$cartpole" campaign show "$work/search_short" --run 7
"$cartpole" campaign "$search" --out "$work/search_short" --set plant.engine=analytic --set duration=0.01 --quiet \
  2> /dev/null && { echo "FAIL: a resumed refused search exits 0" >&2; exit 1; }
[ "$(python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('select count(*) from runs').fetchone()[0])" \
  "$work/search_short/campaign.sqlite")" = 10 ] || { echo "FAIL: the refused search's pre-scans are not 10 rows" >&2; exit 1; }
# Not monotone along the pre-scan (a pass band of theta_peak_abs, which includes theta0): reported
# with every scanned value's result, never bisected.
cat > "$work/not_monotone.yaml" <<YAML
base: $PWD/scenarios/lqr_balance.yaml
seed: 1
vary:
  - key: initial_state.theta
    search: {lower: -0.3, upper: 0.15, tolerance: 0.01}
pass:
  metrics: {theta_peak_abs: {min: 0.1, max: 0.2}}
YAML
expect_error 1 "search of 'initial_state.theta', point 0: not monotone: pass and fail alternate along the pre-scan (-0.3: fail (completed); -0.1875: pass (completed); " \
  "$cartpole" campaign "$work/not_monotone.yaml" --out "$work/not_monotone" --set plant.engine=analytic --set duration=1 --quiet
echo "ok: a search axis prints each point's boundary, shows its probes and refuses a bracket that does not bracket"
