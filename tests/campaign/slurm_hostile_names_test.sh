#!/usr/bin/env bash
# `cartpole campaign --slurm` for a campaign whose name, campaign file, output directory and even
# cartpole executable hold what a shell or sbatch would read as code or patterns: spaces, %, $(...),
# backticks, ;, quotes, #. A fake sbatch on PATH records its argument vector; the generated
# scripts run with a stand-in cartpole that records its own, then with the real one. Nothing the user
# did not ask for is executed (no PWNED file appears), every argument arrives intact, and what
# cannot be carried (a newline, a backslash in the log path, a job id that is not one) is refused.
# Usage: slurm_hostile_names_test.sh CARTPOLE_BINARY WORK_DIR
set -euo pipefail
cartpole=$(realpath "$1")
work=$2
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
fail() { echo "FAIL: $*" >&2; exit 1; }
# Each would create $work/PWNED_<n> if a shell ran it.
hostile() { echo "\$(touch $work/PWNED_$1) \`touch $work/PWNED_$1b\`; touch $work/PWNED_$1c 'q' \"d\" 100% %j %a #x"; }
no_pwned() { if compgen -G "$work/PWNED*" > /dev/null; then ls "$work"/PWNED* >&2; fail "$1: a hostile name was executed"; fi; }

# In a sanitizer build, a copy of cartpole at a hostile path cannot be symbolized: llvm-symbolizer
# reads "module offset" lines, which a path with quotes and spaces breaks, and the process then
# waits on it for good. A sanitizer report still fails the test, unsymbolized.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}symbolize=0"

# The campaign file, in a hostile directory, with a hostile name; the executable, copied into one.
campaign_dir="$work/campaign $(hostile 1)"
bin_dir="$work/bin $(hostile 2)"
out="$work/out $(hostile 3)"
mkdir -p "$campaign_dir" "$bin_dir" "$work/fake_bin" "$work/sbatch_calls"
campaign="$campaign_dir/it's.yaml"
sed -e "s|^name: .*|name: \"sweep $(hostile 4 | sed 's/"/\\\\"/g')\"|" \
    -e "s|^base: .*|base: $(realpath tests/data/campaigns/short_lqr_scenario.yaml)|" \
    -e 's|^samples: 4|samples: 1|' tests/data/campaigns/grid_and_draws.yaml > "$campaign"
hostile_cartpole="$bin_dir/cartpole"
cp "$cartpole" "$hostile_cartpole"

# sbatch: records its argv (NUL-separated), answers as FAKE_SBATCH says.
cat > "$work/fake_bin/sbatch" <<'SBATCH'
#!/usr/bin/env bash
n=$(( $(find "$SBATCH_CALLS" -type f | wc -l) + 1 ))
printf '%s\0' "$@" > "$SBATCH_CALLS/$n"
case "${FAKE_SBATCH:-ok}" in
  ok) echo "sbatch: warning: this line on stderr is no part of the job id" >&2
      if [ "$n" = 1 ]; then echo "4242;cluster_a"; else echo 4243; fi ;;
  chatty) echo "Submitted batch job 12; touch $PWNED_IF_RUN" ;;
  fails) echo "sbatch: error: invalid partition specified: nope" >&2; exit 1 ;;
esac
SBATCH
chmod +x "$work/fake_bin/sbatch"
export SBATCH_CALLS="$work/sbatch_calls" PWNED_IF_RUN="$work/PWNED_jobid"
export PATH="$work/fake_bin:$PATH"

# expect_argv FILE WORD...: the NUL-separated argv in FILE is exactly the words.
expect_argv() {
  local file=$1
  shift
  local -a got
  mapfile -d '' got < "$file"
  if [ "${#got[@]}" -ne "$#" ]; then
    printf '  got: %q\n' "${got[@]}" >&2
    fail "$file: ${#got[@]} arguments, expected $#"
  fi
  local i=0
  for word in "$@"; do
    [ "${got[$i]}" == "$word" ] || fail "$file: argument $((i + 1)) is $(printf %q "${got[$i]}"), expected $(printf %q "$word")"
    i=$((i + 1))
  done
}

"$hostile_cartpole" campaign "$campaign" --out "$out" --slurm --array 3 --keep-telemetry none > "$work/submit.txt"
no_pwned "submitting"
grep -qF "submitted  array job 4242, merge job 4243" "$work/submit.txt" || { cat "$work/submit.txt"; fail "no submission line"; }
expect_argv "$SBATCH_CALLS/1" --parsable "$out/slurm/shards.sbatch"
expect_argv "$SBATCH_CALLS/2" --parsable --dependency=afterok:4242 "$out/slurm/merge.sbatch"
echo "ok: sbatch was run with an argument vector; the job id came from stdout alone (4242 of '4242;cluster_a')"

# The command --dry-run prints, pasted into bash, submits the same two scripts the same way.
rm -rf "$SBATCH_CALLS"/*
"$hostile_cartpole" campaign "$campaign" --out "$out" --slurm --array 3 --keep-telemetry none --dry-run > "$work/dry_run.txt"
submit=$(sed -n 's/^dry run    submit with: //p' "$work/dry_run.txt")
[ -n "$submit" ] || { cat "$work/dry_run.txt"; fail "--dry-run printed no submit command"; }
bash -c "$submit" > /dev/null 2>&1
expect_argv "$SBATCH_CALLS/1" --parsable "$out/slurm/shards.sbatch"
expect_argv "$SBATCH_CALLS/2" --dependency=afterok:4242 "$out/slurm/merge.sbatch"
no_pwned "pasting the --dry-run command"
echo "ok: the command --dry-run prints, pasted into bash, submits the hostile-named scripts intact"

for script in shards merge; do bash -n "$out/slurm/$script.sbatch" || fail "$script.sbatch is not valid bash"; done
# The log path as sbatch reads a directive: one double-quoted value, \" for a quote, %% for a %.
escaped=${out//%/%%}
escaped=${escaped//\"/\\\"}
grep -qxF "#SBATCH --output=\"$escaped/slurm/shard_%a.log\"" "$out/slurm/shards.sbatch" ||
  { grep SBATCH "$out/slurm/shards.sbatch"; fail "the shards' --output is not the escaped directory"; }
grep -qxF "#SBATCH --job-name=cartpole-campaign" "$out/slurm/shards.sbatch" || fail "a hostile name became a job name"
echo "ok: the #SBATCH lines carry the directory escaped, and no hostile job name"

# The scripts, run as Slurm would, with a stand-in executable that records its argv.
mv "$hostile_cartpole" "$hostile_cartpole.real"
printf '#!/usr/bin/env bash\nprintf "%%s\\0" "$@" > "$ARGV_RECORD"\n' > "$hostile_cartpole"
chmod +x "$hostile_cartpole"
ARGV_RECORD="$work/shard_argv" SLURM_ARRAY_TASK_ID=2 bash "$out/slurm/shards.sbatch"
expect_argv "$work/shard_argv" campaign "$campaign" --out "$out/shards/2" --shard 2/3 --workers 1 \
  --keep-telemetry none --quiet
ARGV_RECORD="$work/merge_argv" bash "$out/slurm/merge.sbatch"
expect_argv "$work/merge_argv" campaign merge --out "$out" --shard-list "$out/slurm/shards.txt"
[ "$(cat "$out/slurm/shards.txt")" == "$(printf '%s\n' "$out/shards/1" "$out/shards/2" "$out/shards/3")" ] ||
  fail "shards.txt does not list the three shard directories"
no_pwned "running the scripts"
echo "ok: the scripts pass every hostile path to cartpole as one intact argument"

# And with the real executable: the shards and the merge land in the hostile directory, equal to
# one process.
mv "$hostile_cartpole.real" "$hostile_cartpole"
for task in 3 1 2; do SLURM_ARRAY_TASK_ID=$task bash "$out/slurm/shards.sbatch"; done
bash "$out/slurm/merge.sbatch" > "$work/merge.txt"
"$cartpole" campaign "$campaign" --out "$work/local" --workers 2 --keep-telemetry none --quiet --no-report
cmp "$work/local/summary.json" "$out/summary.json" || fail "the merged hostile-named campaign differs from one process"
no_pwned "running the campaign"
echo "ok: 3 shards in a hostile directory merged = one process"

# The report's "reproduce" command, pasted into a shell, runs `cartpole campaign show` on the
# hostile directory as one argument (cartpole here a function that records its argv).
command=$(grep -o 'cartpole campaign show [^<]*' "$out/report.html" |
  sed -n -e "s/&#39;/'/g" -e 's/&quot;/"/g' -e 's/&lt;/</g' -e 's/&gt;/>/g' -e 's/&amp;/\&/g' -e 1p)
[ -n "$command" ] || fail "the report shows no reproduce command"
mkdir -p "$work/paste"
(
  cd "$work/paste"
  calls=0
  cartpole() { calls=$((calls + 1)); printf '%s\0' "$@" > "reproduce_$calls"; }
  eval "$command"
)
run_index=$(printf '%s' "$command" | sed -E 's/.* --run ([0-9]+).*/\1/')
expect_argv "$work/paste/reproduce_1" campaign show "$out" --run "$run_index"
expect_argv "$work/paste/reproduce_2" run run.yaml --out "run_$run_index"
no_pwned "pasting the report's command"
echo "ok: the report's reproduce command, pasted into bash, passes the hostile directory intact"

# What cannot be carried is refused, naming the option or field; nothing is submitted.
expect_refusal() {
  local message=$1
  shift
  rm -rf "$SBATCH_CALLS"/*
  set +e
  "$@" > "$work/refusal.txt" 2>&1
  local code=$?
  set -e
  [ "$code" -eq 1 ] || { cat "$work/refusal.txt"; fail "exit $code, expected 1: $*"; }
  grep -qF -- "$message" "$work/refusal.txt" || { cat "$work/refusal.txt"; fail "no '$message'"; }
}
newline_out="$work/two
lines"
expect_refusal "error: --out: expected a path on one line, without control characters; it holds a newline" \
  "$cartpole" campaign "$campaign" --out "$newline_out" --slurm --dry-run
expect_refusal "name: expected a name on one line, without control characters; it holds a newline" \
  "$cartpole" campaign tests/data/campaigns/bad_name_with_a_newline.yaml --out "$work/refused" --slurm --dry-run
expect_refusal "error: --out '$work/back\\slash': a backslash cannot be written in sbatch's --output" \
  "$cartpole" campaign "$campaign" --out "$work/back\\slash" --slurm --dry-run
[ ! -e "$newline_out" ] && [ ! -e "$work/refused" ] && [ ! -e "$work/back\\slash" ] || fail "a refused campaign wrote its directory"
FAKE_SBATCH=chatty expect_refusal "sbatch printed 'Submitted batch job 12; touch $PWNED_IF_RUN' on stdout, not a job id" \
  "$cartpole" campaign "$campaign" --out "$work/chatty" --slurm
[ "$(find "$SBATCH_CALLS" -type f | wc -l)" -eq 1 ] || fail "the merge job was submitted after a bad job id"
FAKE_SBATCH=fails expect_refusal "sbatch failed (exit 1): sbatch: error: invalid partition specified: nope [command: sbatch --parsable" \
  "$cartpole" campaign "$campaign" --out "$work/fails" --slurm
no_pwned "the refusals"
echo "ok: a newline, a backslash in the log path, a job id that is not one and a failing sbatch are refused (exit 1)"

# Many shards: the merge job's command line stays short (the shard directories are in a file).
"$cartpole" campaign "$campaign" --out "$work/many" --slurm --array 20000 --dry-run > /dev/null
[ "$(wc -c < "$work/many/slurm/merge.sbatch")" -lt 1000 ] || fail "merge.sbatch grows with the array"
[ "$(wc -l < "$work/many/slurm/shards.txt")" -eq 20000 ] || fail "shards.txt does not list 20000 shards"
"$cartpole" campaign "$campaign" --out "$work/many" --slurm --array 2 --dry-run --no-report > /dev/null
grep -q -- "--shard-list $work/many/slurm/shards.txt --no-report\$" "$work/many/slurm/merge.sbatch" ||
  fail "campaign --slurm --no-report did not reach the merge job"
echo "ok: an array of 20000 shards gives a merge.sbatch under 1000 bytes"
