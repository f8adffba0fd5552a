#!/usr/bin/env bash
# Builds and runs every benchmark in bench/ and writes a short report with the ratios the project
# tracks (REPORT.md + report.json):
#   - closed-loop step vs raw Bullet step
#   - Bullet semi-implicit vs Bullet RK4 vs closed-form plant (per 1 ms step)
#   - real-time factor of the 20 s paper scenario without video (cartpole run, Bullet and analytic)
#   - in-process video generation vs the render -> ffmpeg-pipe method
# A benchmark that is missing, fails to build or fails to run is reported as "not measured".
#
# Usage: scripts/bench_report.sh [OUT_DIR]        (default bench/report)
# Environment: BUILD_DIR (default build/bench-report), BENCH_ARGS (default --benchmark_min_time=0.2),
#              RUNS (cartpole runs per scenario for the real-time factor, median taken; default 3).
set -uo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$(realpath -m "${1:-$top/bench/report}")
build=$(realpath -m "${BUILD_DIR:-$top/build/bench-report}")
bench_args=${BENCH_ARGS:---benchmark_min_time=0.2}
runs=${RUNS:-3}
raw="$out/raw"
mkdir -p "$raw"
rm -f "$raw"/*.json "$raw"/*.log "$raw"/*.txt

log() { echo "bench_report: $*" >&2; }

log "configuring $build (Release)"
if ! cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCARTPOLE_BUILD_TESTS=OFF \
     -DCARTPOLE_BUILD_BENCH=ON >"$raw/configure.log" 2>&1; then
  log "configure failed (see $raw/configure.log); the report will say 'not measured'"
fi

# Benchmark executables: every add_executable() in bench/CMakeLists.txt; the Google Benchmark ones
# are those linked with benchmark::benchmark.
mapfile -t targets < <(sed -n 's/^[[:space:]]*add_executable(\([A-Za-z0-9_]*\).*/\1/p' "$top/bench/CMakeLists.txt")
is_google_benchmark() {
  tr '\n' ' ' <"$top/bench/CMakeLists.txt" | grep -Eq "target_link_libraries\($1 [^)]*benchmark::benchmark"
}

status_lines=()
for target in "${targets[@]}" cartpole; do
  if cmake --build "$build" -j2 --target "$target" >"$raw/build_$target.log" 2>&1; then
    status_lines+=("$target built")
  else
    status_lines+=("$target BUILD FAILED")
    log "build of $target failed (see $raw/build_$target.log)"
  fi
done

exe_of() { find "$build" -type f -perm -u+x -name "$1" 2>/dev/null | head -n1; }

for target in "${targets[@]}"; do
  exe=$(exe_of "$target")
  [ -n "$exe" ] || continue
  if is_google_benchmark "$target"; then
    log "running $target"
    # shellcheck disable=SC2086
    if ! (cd "$top" && "$exe" $bench_args --benchmark_out="$raw/$target.json" --benchmark_out_format=json \
          >"$raw/$target.log" 2>&1); then
      log "$target failed (see $raw/$target.log)"
      status_lines+=("$target RUN FAILED")
    fi
  else
    log "running $target (not a Google Benchmark: its output goes into the report's appendix)"
    (cd "$top" && timeout 600 "$exe" >"$raw/$target.txt" 2>&1) || status_lines+=("$target RUN FAILED")
  fi
done

# Real-time factor of the 20 s paper scenarios without video: the run's own timing (run.json).
cartpole=$(exe_of cartpole)
if [ -n "$cartpole" ]; then
  for scenario in paper_case1 paper_case1_analytic paper_case2 paper_case2_analytic; do
    for i in $(seq 1 "$runs"); do
      dir="$raw/run_${scenario}_$i"
      if (cd "$top" && "$cartpole" run "scenarios/$scenario.yaml" --out "$dir" --quiet >"$raw/run_$scenario.log" 2>&1); then
        cp "$dir/run.json" "$raw/run_${scenario}_$i.json"
      fi
      rm -rf "$dir"
    done
  done
fi

printf '%s\n' "${status_lines[@]}" >"$raw/status.txt"
/usr/bin/python3 - "$raw" "$out" <<'PY'
import glob, json, os, re, statistics, sys

raw, out = sys.argv[1], sys.argv[2]
UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

# name -> ns per iteration (median aggregate when repetitions were run, else the single run)
bench, sources = {}, {}
for path in sorted(glob.glob(os.path.join(raw, "*.json"))):
    if os.path.basename(path).startswith("run_"):
        continue
    try:
        doc = json.load(open(path))
    except (OSError, ValueError):
        continue
    for b in doc.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        ns = b["real_time"] * UNIT.get(b.get("time_unit", "ns"), 1.0)
        if b.get("run_type") == "aggregate" or name not in bench:
            bench[name], sources[name] = ns, os.path.basename(path)[:-5]

def find(*patterns, exclude=None):
    """First benchmark whose name matches every pattern (case-insensitive)."""
    for name in sorted(bench):
        if all(re.search(p, name, re.I) for p in patterns) and not (exclude and re.search(exclude, name, re.I)):
            return name
    return None

rtf = {}
for scenario in ("paper_case1", "paper_case1_analytic", "paper_case2", "paper_case2_analytic"):
    values = []
    for path in glob.glob(os.path.join(raw, "run_%s_[0-9]*.json" % scenario)):
        values.append(json.load(open(path)).get("real_time_factor"))
    values = [v for v in values if v]
    rtf[scenario] = {"median": statistics.median(values), "runs": len(values)} if values else None

report = {"ratios": {}, "benchmarks_ns_per_iteration": bench, "real_time_factor": rtf}
lines = ["# Benchmark report", "", "Produced by `scripts/bench_report.sh` (Release build, %s)." % os.uname().nodename, ""]

def ratio(key, title, numerator, denominator, meaning):
    entry = {"title": title, "numerator": numerator, "denominator": denominator}
    if numerator in bench and denominator in bench:
        entry["value"] = bench[numerator] / bench[denominator]
        text = "%.2f  (%s %.0f ns / %s %.0f ns) — %s" % (entry["value"], numerator, bench[numerator],
                                                          denominator, bench[denominator], meaning)
    else:
        entry["value"] = None
        missing = [n for n in (numerator, denominator) if n not in bench] if numerator and denominator else []
        text = "not measured (missing benchmark%s: %s)" % ("s" if len(missing) != 1 else "",
                                                           ", ".join(m or "?" for m in missing) or "no match")
    report["ratios"][key] = entry
    lines.append("| %s | %s |" % (title, text))

semi = find(r"bullet", r"semi")
rk4 = find(r"bullet", r"rk4")
analytic = find(r"analytic|closed.?form")
closed_loop = find(r"closed.?loop", exclude=r"video|render")
video = find(r"video|encode", exclude=r"pipe|ffmpeg")
pipe = find(r"pipe|ffmpeg")

lines += ["## Ratios", "", "| ratio | value |", "|---|---|"]
ratio("closed_loop_vs_bullet_step", "closed-loop step / raw Bullet RK4 step", closed_loop, rk4,
      "cost of sensors + controller + actuator + tape on top of the physics")
ratio("bullet_rk4_vs_semi_implicit", "Bullet RK4 step / Bullet semi-implicit step", rk4, semi,
      "RK4 runs the engine 4 times per step")
ratio("bullet_semi_implicit_vs_closed_form", "Bullet semi-implicit step / closed-form RK4 step", semi, analytic,
      "engine overhead against the 4-state closed form")
ratio("bullet_rk4_vs_closed_form", "Bullet RK4 step / closed-form RK4 step", rk4, analytic,
      "what the true (engine) plant costs over the reference")
ratio("video_vs_ffmpeg_pipe", "in-process video / render -> ffmpeg pipe", video, pipe,
      "< 1: the in-process encoder is faster")
for scenario, entry in rtf.items():
    key = "real_time_factor_" + scenario
    if entry:
        report["ratios"][key] = {"title": "real-time factor, " + scenario, "value": entry["median"]}
        lines.append("| real-time factor, `%s` (20 s, no video) | %.0fx (median of %d runs of `cartpole run`) |"
                     % (scenario, entry["median"], entry["runs"]))
    else:
        report["ratios"][key] = {"title": "real-time factor, " + scenario, "value": None}
        lines.append("| real-time factor, `%s` | not measured (cartpole missing or the run failed) |" % scenario)

lines += ["", "## All benchmarks", "", "| benchmark | executable | ns / iteration |", "|---|---|---|"]
for name in sorted(bench):
    lines.append("| %s | %s | %.1f |" % (name, sources[name], bench[name]))
if not bench:
    lines.append("| (none measured) | | |")
status = open(os.path.join(raw, "status.txt")).read().split("\n") if os.path.exists(os.path.join(raw, "status.txt")) else []
lines += ["", "## Build and run status", ""] + ["- " + s for s in status if s]
for path in sorted(glob.glob(os.path.join(raw, "*.txt"))):
    if os.path.basename(path) == "status.txt":
        continue
    lines += ["", "## Output of %s" % os.path.basename(path)[:-4], "", "```", open(path).read().rstrip()[-6000:], "```"]
report["status"] = [s for s in status if s]

def write(path, text):  # atomically, like the simulator's outputs
    tmp = path + ".tmp"
    open(tmp, "w").write(text)
    os.replace(tmp, path)

write(os.path.join(out, "report.json"), json.dumps(report, indent=2) + "\n")
write(os.path.join(out, "REPORT.md"), "\n".join(lines) + "\n")
print("\n".join(lines[:lines.index("## All benchmarks")]))
print("bench_report: wrote %s/REPORT.md and report.json" % out)
PY
