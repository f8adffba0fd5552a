#!/usr/bin/env bash
# A finished campaign on a read-only file system can be read: report, show and merge (its shards
# are only read). chmod -w proves nothing here (the tests may run as root, who writes anyway), so
# the campaign directory is bind-mounted read-only in a private mount namespace (unshare -rm):
# the kernel itself then refuses every write under it, which the test checks first. Without user
# namespaces the test is skipped (exit 77), not passed.
# Usage: read_only_campaign_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$cartpole" campaign tests/data/campaigns/grid_and_draws.yaml --out "$work/c" --workers 2 --keep-telemetry none \
  --quiet --no-report
if ! unshare -rm true 2> /dev/null; then
  echo "skipped: no user and mount namespaces here (unshare -rm)"
  exit 77
fi
unshare -rm bash -euo pipefail -c '
  cartpole=$1 campaign_dir=$2 work=$3
  mount --bind -o ro "$campaign_dir" "$campaign_dir"
  if touch "$campaign_dir/probe" 2> /dev/null; then echo "FAIL: the bind mount is writable" >&2; exit 1; fi
  "$cartpole" campaign report "$campaign_dir" --out "$work/report.html" --no-video --worst 1
  "$cartpole" campaign show "$campaign_dir" --run 3 > "$work/run3.yaml"
  "$cartpole" campaign merge --out "$work/merged" "$campaign_dir" --no-report > /dev/null
' _ "$cartpole" "$work/c" "$work"
grep -q "Campaign report: grid_and_draws" "$work/report.html"
grep -q "^# Run 3 of campaign 'grid_and_draws'" "$work/run3.yaml"
[ -f "$work/merged/campaign.sqlite" ]
# Reading left nothing in the campaign directory (no -wal or -shm made beside the database).
if ls "$work/c" | grep -q -- "-shm\|-wal"; then echo "FAIL: reading left SQLite files: $(ls "$work/c")" >&2; exit 1; fi
echo "ok: report, show and merge read a campaign on a read-only mount"
