#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) in the asan preset's build (clang, ASan, UBSan, coverage;
# build/asan, which scripts/test.sh has already built for the sanitized suite), and runs each on a copy of its seed corpus (tests/fuzz/corpus/<target>/). Exits non-zero on any finding
# (a crash, an exception other than cartpole::Error, a sanitizer report, a leak, a timeout); the
# input that caused it is saved to <build dir>/findings/. Usage:
#   scripts/fuzz.sh            smoke: 2000 executions per target (the README's test command)
#   scripts/fuzz.sh 1000000    that many executions per target
#   scripts/fuzz.sh 600s       that many seconds per target
# Further arguments go to every libFuzzer run (e.g. -max_len=8192).
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
budget=${1:-2000}
shift || true
# A wall-clock bound on each target as well: libFuzzer's own limits act from a watchdog thread,
# which once left a process whose main thread looped inside yaml-cpp running for 90 minutes.
if [[ $budget =~ ^[0-9]+s$ ]]; then
  limit=(-max_total_time="${budget%s}")
  wall=$((${budget%s} + 300))
elif [[ $budget =~ ^[0-9]+$ ]]; then
  limit=(-runs="$budget")
  wall=$((600 + budget / 50))
else
  echo "fuzz.sh: expected a number of executions (2000) or of seconds (60s), got '$budget'" >&2
  exit 1
fi

targets=(urdf_loader scenario_loader telemetry_reader golden_reader campaign_file campaign_database)
build=build/asan
cmake --preset asan >/dev/null
cmake --build --preset asan --target "${targets[@]/%/_fuzz}"

# The targets write each input to a file (the readers take paths): a RAM disk when there is one.
scratch_root=${TMPDIR:-/tmp}
[ -d /dev/shm ] && [ -w /dev/shm ] && scratch_root=/dev/shm
work=$(mktemp -d "$scratch_root/cartpole_fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
findings=$build/findings
mkdir -p "$findings"
export LSAN_OPTIONS="suppressions=$top/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1"

failed=()
for target in "${targets[@]}"; do
  # libFuzzer adds what it learns to the first corpus directory: a copy, so the seeds stay as
  # committed.
  mkdir -p "$work/corpus/$target"
  cp tests/fuzz/corpus/"$target"/* "$work/corpus/$target/"
  log=$work/$target.log
  echo "fuzz: $target (${limit[*]})"
  if TMPDIR=$work timeout --kill-after=10 "$wall" "$build/tests/fuzz/${target}_fuzz" "${limit[@]}" -timeout=25 -rss_limit_mb=2048 \
      -artifact_prefix="$findings/$target-" "$@" "$work/corpus/$target" >"$log" 2>&1; then
    grep -E '^Done [0-9]+ runs' "$log" | sed "s/^/fuzz: $target: /"
  else
    cat "$log" >&2
    failed+=("$target")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FINDINGS in ${failed[*]}; the inputs are in $findings/" >&2
  exit 1
fi
echo "fuzz: no findings in ${targets[*]}"
