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
