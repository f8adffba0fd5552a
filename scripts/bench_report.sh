#!/usr/bin/env bash
# Builds and runs every benchmark in bench/ and writes a short report with the ratios the project
# tracks (REPORT.md + report.json):
#   - closed-loop step vs raw Bullet step
#   - Bullet semi-implicit vs Bullet RK4 vs closed-form plant (per 1 ms step)
#   - real-time factor of the 20 s paper scenario without video (cartpole run, Bullet and analytic)
#   - in-process video generation vs the render -> ffmpeg-pipe method
#   - campaigns: per-run overhead over the simulator's own run cost, 2 workers vs 1, runs/s of the
#     1,000-run Monte Carlo of paper case 1 (bench/campaign_bench, --quick: shard 1/10 of it), and
#     the runs per point of a search axis to 1 % of its bracket
#   - the issue-25 targets, one line each saying met or not, from ratios of the same run
#   - `cartpole identify` (bench/identify_bench --seeds 20, issue 21): the 20 s, 8-parameter fit's
#     CPU time against 10 s with its Ceres iterations and time per iteration, and the accuracy
#     targets over 20 noise seeds, a line each
#   - "cartpole vs the anchors on this machine": a pure-Python cart-pole step (the classic gym
#     CartPole equations in plain Python, timed here by python3) measured, MuJoCo quoted
#   - the Python module's targets (bench/python_bench.py, issue 20): a Python controller's overhead
#     per update, paper case 2's real-time factor with one, CartPoleEnv.step and VectorEnv steps/s
# A benchmark that is missing, fails to build or fails to run is reported as "not measured".
#
# Usage: scripts/bench_report.sh [OUT_DIR]        (default bench/report)
# Environment: BUILD_DIR (default build/bench-report), BENCH_ARGS (default --benchmark_min_time=0.2),
#              RUNS (cartpole runs per scenario for the real-time factor, median taken; default 3),
#              REPORT_ONLY=1 (rewrite the report from OUT_DIR/raw without building or running),
#              BENCH_TARGETS="plant_step_bench closed_loop_bench" (only these benchmarks, for a brief
#              run on a shared machine; the others are then "not measured"; python_bench names
#              bench/python_bench.py, which needs the Python module built).
set -uo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$(realpath -m "${1:-$top/bench/report}")
build=$(realpath -m "${BUILD_DIR:-$top/build/bench-report}")
bench_args=${BENCH_ARGS:---benchmark_min_time=0.2}
runs=${RUNS:-3}
raw="$out/raw"
mkdir -p "$raw"

log() { echo "bench_report: $*" >&2; }

if [ -z "${REPORT_ONLY:-}" ]; then
rm -f "$raw"/*.json "$raw"/*.log "$raw"/*.txt "$raw"/*.steps "$raw"/loadavg.*
# The machine may be shared: the load around the run goes into the report.
cp /proc/loadavg "$raw/loadavg.before" 2>/dev/null || true

# A fresh build directory is configured for Release without tests; an existing one keeps its cache.
configure=(cmake -S "$top" -B "$build")
if [ ! -f "$build/CMakeCache.txt" ]; then
  configure+=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DCARTPOLE_BUILD_TESTS=OFF -DCARTPOLE_BUILD_BENCH=ON)
fi
log "configuring $build"
if ! "${configure[@]}" >"$raw/configure.log" 2>&1; then
  log "configure failed (see $raw/configure.log); the report will say 'not measured'"
fi

# Benchmark executables: every add_executable() in bench/CMakeLists.txt; the Google Benchmark ones
# are those linked with benchmark::benchmark.
mapfile -t targets < <(sed -n 's/^[[:space:]]*add_executable(\([A-Za-z0-9_]*\).*/\1/p' "$top/bench/CMakeLists.txt")
run_python_bench=1
if [ -n "${BENCH_TARGETS:-}" ]; then
  selected=()
  run_python_bench=
  for target in $BENCH_TARGETS; do
    if [ "$target" = python_bench ]; then
      run_python_bench=1
    elif printf '%s\n' "${targets[@]}" | grep -qx "$target"; then
      selected+=("$target")
    else
      echo "bench_report: BENCH_TARGETS: '$target' is not a benchmark in bench/CMakeLists.txt (expected one of: ${targets[*]} python_bench)" >&2
      exit 1
    fi
  done
  targets=("${selected[@]}")
fi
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
    args=()
    [ "$target" = campaign_bench ] && args=(--quick)  # the Monte Carlo on shard 1/10, extrapolated
    [ "$target" = identify_bench ] && args=(--seeds 20)  # timing (seed 1) and accuracy over 20 seeds
    (cd "$top" && timeout 600 "$exe" "${args[@]}" >"$raw/$target.txt" 2>&1) || status_lines+=("$target RUN FAILED")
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
        # physics steps = telemetry rows - 1 (header excluded), for the per-step closed-loop cost
        echo $(( $(wc -l <"$dir/telemetry.csv") - 2 )) >"$raw/run_${scenario}_$i.steps"
      fi
      rm -rf "$dir"
    done
  done
fi

# The pure-Python anchor: the classic gym CartPole step (its equations and Euler update, written in
# plain Python as gym's CartPoleEnv.step does per call), with the Table 1 parameters at 1 ms and
# the same saturated PD force as bench/plant_step_bench; and the same equations under classical RK4.
log "timing the pure-Python cart-pole step (python3)"
if ! /usr/bin/python3 - "$raw/python_cartpole_anchor.json" <<'PY' >"$raw/python_anchor.log" 2>&1; then
import json, math, sys, time

G, M_CART, M_POLE, HALF_LENGTH, DT = 9.8, 0.5, 0.2, 0.5, 1e-3
TOTAL, POLEMASS_LENGTH = M_CART + M_POLE, M_POLE * HALF_LENGTH

def accelerations(x_dot, theta, theta_dot, force):  # gym's CartPoleEnv equations (Florian 2007)
    costheta, sintheta = math.cos(theta), math.sin(theta)
    temp = (force + POLEMASS_LENGTH * theta_dot * theta_dot * sintheta) / TOTAL
    thetaacc = (G * sintheta - costheta * temp) / (HALF_LENGTH * (4.0 / 3.0 - M_POLE * costheta * costheta / TOTAL))
    return temp - POLEMASS_LENGTH * thetaacc * costheta / TOTAL, thetaacc

def euler(s, force):  # gym's "euler" kinematics integrator
    x, x_dot, theta, theta_dot = s
    xacc, thetaacc = accelerations(x_dot, theta, theta_dot, force)
    return (x + DT * x_dot, x_dot + DT * xacc, theta + DT * theta_dot, theta_dot + DT * thetaacc)

def rk4(s, force):
    def f(s):
        xacc, thetaacc = accelerations(s[1], s[2], s[3], force)
        return (s[1], xacc, s[3], thetaacc)
    k1 = f(s)
    k2 = f(tuple(a + 0.5 * DT * b for a, b in zip(s, k1)))
    k3 = f(tuple(a + 0.5 * DT * b for a, b in zip(s, k2)))
    k4 = f(tuple(a + DT * b for a, b in zip(s, k3)))
    return tuple(a + DT / 6.0 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4))

def rate(step, seconds=0.3):
    start, steps, s = (0.0, 0.0, 0.05, 0.0), 0, (0.0, 0.0, 0.05, 0.0)
    begin = time.process_time()  # CPU time, as the report's other figures
    while True:
        for _ in range(2000):  # restart every 2 s of simulated time, as plant_step_bench does
            x, x_dot, theta, theta_dot = s
            force = min(10.0, max(-10.0, 25.0 * theta + 4.0 * theta_dot + 0.5 * x + 1.0 * x_dot))
            s = step(s, force)
        steps += 2000
        s = start
        elapsed = time.process_time() - begin
        if elapsed >= seconds:
            return steps / elapsed

json.dump({"python": sys.version.split()[0], "euler_steps_per_s": rate(euler), "rk4_steps_per_s": rate(rk4)},
          open(sys.argv[1], "w"))
PY
  status_lines+=("pure-Python anchor RUN FAILED (see $raw/python_anchor.log)")
fi

# The Python module's targets: bench/python_bench.py on the module of this build (its "target" lines
# go into the report with the others).
if [ -n "$run_python_bench" ]; then
  if cmake --build "$build" -j2 --target cartpole_python_module >"$raw/build_python_module.log" 2>&1; then
    log "running bench/python_bench.py"
    (cd "$top" && PYTHONPATH="$build/python" timeout 600 /usr/bin/python3 bench/python_bench.py >"$raw/python_bench.txt" 2>&1) \
      || status_lines+=("python_bench RUN FAILED (see $raw/python_bench.txt)")
  else
    status_lines+=("python_bench: the Python module did not build (see $raw/build_python_module.log)")
  fi
fi

printf '%s\n' "${status_lines[@]}" >"$raw/status.txt"
cp /proc/loadavg "$raw/loadavg.after" 2>/dev/null || true
fi  # REPORT_ONLY
/usr/bin/python3 - "$raw" "$out" <<'PY'
import glob, json, os, re, statistics, sys

raw, out = sys.argv[1], sys.argv[2]
UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

# name -> ns per physics step when the benchmark counts "steps/s", else CPU ns per iteration (CPU
# time: the machine is shared, and wall time then measures the neighbours). Median aggregate when
# repetitions were run, else the single run.
bench, sources, per, counters = {}, {}, {}, {}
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
        if b.get("steps/s"):
            ns, unit = 1e9 / b["steps/s"], "ns/step"
        else:
            ns, unit = b["cpu_time"] * UNIT.get(b.get("time_unit", "ns"), 1.0), "ns/iteration (CPU)"
        if b.get("run_type") == "aggregate" or name not in bench:
            bench[name], sources[name], per[name] = ns, os.path.basename(path)[:-5], unit
            counters[name] = {k: v for k, v in b.items() if k == "real_time_factor"}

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

report = {"ratios": {}, "benchmarks": {}, "real_time_factor": rtf}
lines = ["# Benchmark report", "", "Produced by `scripts/bench_report.sh` (Release build, %s)." % os.uname().nodename]
def load_average(when):
    path = os.path.join(raw, "loadavg." + when)
    return " ".join(open(path).read().split()[:3]) if os.path.exists(path) else "unknown"
report["load_average"] = {"before": load_average("before"), "after": load_average("after")}
lines += ["Load average (1, 5, 15 min) before the benchmarks: %s; after: %s (on %d cores)." % (
    report["load_average"]["before"], report["load_average"]["after"], os.cpu_count() or 0), ""]

def ratio(key, title, numerator, denominator, meaning):
    entry = {"title": title, "numerator": numerator, "denominator": denominator}
    if numerator in bench and denominator in bench:
        entry["value"] = bench[numerator] / bench[denominator]
        text = "%.2f  (%s %.0f %s / %s %.0f %s) — %s" % (entry["value"], numerator, bench[numerator], per[numerator],
                                                          denominator, bench[denominator], per[denominator], meaning)
    else:
        entry["value"] = None
        sides = title.split(" / ")
        missing = [side for side, name in zip(sides, (numerator, denominator)) if name not in bench]
        text = "not measured (no benchmark for: %s)" % "; ".join(missing)
    report["ratios"][key] = entry
    lines.append("| %s | %s |" % (title, text))

semi = find(r"bullet", r"semi")
rk4 = find(r"bullet", r"rk4")
analytic = find(r"analytic|closed.?form")
closed_loop = find(r"closed.?loop", r"rk4", exclude=r"video|render")
raw_rk4 = find(r"raw", r"bullet", r"rk4") or rk4  # the baseline measured beside the closed loop
video = find(r"video|encode", exclude=r"pipe|ffmpeg")
pipe = find(r"pipe|ffmpeg")

if closed_loop is None:
    # No closed-loop benchmark: the per-step wall time of the 20 s Bullet RK4 paper run (sensors,
    # controller, actuator, disturbances and tape recording included), median over the runs.
    per_step = []
    for path in glob.glob(os.path.join(raw, "run_paper_case1_[0-9]*.json")):
        steps_path = path[:-5] + ".steps"
        wall = json.load(open(path)).get("wall_time")
        if wall and os.path.exists(steps_path) and int(open(steps_path).read()) > 0:
            per_step.append(wall * 1e9 / int(open(steps_path).read()))
    if per_step:
        closed_loop = "cartpole run paper_case1 (per step)"
        bench[closed_loop], sources[closed_loop] = statistics.median(per_step), "cartpole"
        per[closed_loop] = "ns/step (wall)"
lines += ["## Ratios", "", "| ratio | value |", "|---|---|"]
ratio("closed_loop_vs_bullet_step", "closed-loop step / raw Bullet RK4 step", closed_loop, raw_rk4,
      "cost of sensors + controller + actuator + tape on top of the physics")
ratio("bullet_rk4_vs_semi_implicit", "Bullet RK4 step / Bullet semi-implicit step", rk4, semi,
      "RK4 runs the engine 4 times per step")
ratio("bullet_semi_implicit_vs_closed_form", "Bullet semi-implicit step / closed-form RK4 step", semi, analytic,
      "engine overhead against the 4-state closed form")
ratio("bullet_rk4_vs_closed_form", "Bullet RK4 step / closed-form RK4 step", rk4, analytic,
      "what the true (engine) plant costs over the reference")
if video and pipe:
    ratio("video_vs_ffmpeg_pipe", "in-process video / render -> ffmpeg pipe", video, pipe,
          "< 1: the in-process encoder is faster")
else:
    # bench/video_bench is a plain program: read its end-to-end times from its printed table.
    text = open(os.path.join(raw, "video_bench.txt")).read() if os.path.exists(os.path.join(raw, "video_bench.txt")) else ""
    ours = re.search(r"end to end, in-process\s+([0-9.]+) s", text)
    theirs = re.search(r"end to end, ffmpeg CLI pipe\s+([0-9.]+) s", text)
    entry = {"title": "in-process video / render -> ffmpeg pipe", "numerator": "video_bench in-process",
             "denominator": "video_bench ffmpeg CLI pipe"}
    if ours and theirs and float(theirs.group(1)) > 0:
        entry["value"] = float(ours.group(1)) / float(theirs.group(1))
        lines.append("| %s | %.2f  (in-process %s s / ffmpeg pipe %s s, same frames; from video_bench) — "
                     "< 1: the in-process encoder is faster |" % (entry["title"], entry["value"], ours.group(1), theirs.group(1)))
    else:
        entry["value"] = None
        lines.append("| %s | not measured (no video benchmark output) |" % entry["title"])
    report["ratios"]["video_vs_ffmpeg_pipe"] = entry
# The video on several render threads (video_bench's own lines, same run).
video_text = open(os.path.join(raw, "video_bench.txt")).read() if os.path.exists(os.path.join(raw, "video_bench.txt")) else ""
threads_match = re.search(r"ratio (\d+) threads / 1 thread\s+([0-9.]+)x", video_text)
bound_match = re.search(r"(\d+)-core bound\s+([0-9.]+) fps = .*?; ([0-9.]+)% of it reached", video_text)
load_match = re.search(r"load average before\s+([0-9.]+)", video_text)
for key, title, match, group, fmt, meaning in [
        ("video_threads_vs_one", "video end to end, N render threads / 1", threads_match, 2, "%.2fx",
         "target >= 1.6x at 640x480, 4x MSAA, HUD, x264 veryfast"),
        ("video_share_of_core_bound", "video end to end, share of cores / (t_render + t_encode), CPU costs", bound_match, 3,
         "%.0f %%", "target >= 90 %")]:
    entry = {"title": title, "value": float(match.group(group)) if match else None}
    report["ratios"][key] = entry
    if match:
        met = entry["value"] >= (1.6 if key == "video_threads_vs_one" else 90.0)
        lines.append("| %s | %s — %s: %s (video_bench; load average %s at its start) |" %
                     (title, fmt % entry["value"], meaning, "met" if met else "NOT met",
                      load_match.group(1) if load_match else "?"))
    else:
        lines.append("| %s | not measured (no video_bench output) |" % title)
# bench/campaign_bench is a plain program too: its campaign ratios, read from its printed lines.
campaign_text = open(os.path.join(raw, "campaign_bench.txt")).read() if os.path.exists(os.path.join(raw, "campaign_bench.txt")) else ""
def campaign_ratio(key, title, pattern, section, fmt, meaning):
    # `section`: the text after which the pattern is searched ("Bullet RK4:" or "closed form:").
    text = campaign_text[campaign_text.find(section):] if section and section in campaign_text else campaign_text
    match = re.search(pattern, text)
    entry = {"title": title, "value": float(match.group(1)) if match else None}
    report["ratios"][key] = entry
    if match:
        lines.append("| %s | %s — %s (campaign_bench) |" % (title, fmt % entry["value"], meaning))
    else:
        lines.append("| %s | not measured (no campaign_bench output) |" % title)
campaign_ratio("campaign_overhead_bullet", "campaign per-run overhead, Bullet RK4 (1 worker)",
               r"campaign overhead per run: ([-+0-9.]+) % wall", "Bullet RK4:", "%+.2f %%",
               "wall time of run_campaign over run_scenario on the same pre-loaded runs; target <= 5 %")
campaign_ratio("campaign_overhead_closed_form", "campaign per-run overhead, closed form (1 worker)",
               r"campaign overhead per run: ([-+0-9.]+) % wall", "closed form:", "%+.2f %%",
               "same, closed-form plant (shorter runs: the per-row SQLite commit weighs more); target <= 5 %")
campaign_ratio("campaign_speedup_2_workers_bullet", "campaign 2 workers / 1 worker, Bullet",
               r"Bullet +\d+ runs: .*speedup ([0-9.]+)x", None, "%.2fx", "target >= 1.85x on 2 cores")
campaign_ratio("campaign_speedup_2_workers_closed_form", "campaign 2 workers / 1 worker, closed form",
               r"closed +\d+ runs: .*speedup ([0-9.]+)x", None, "%.2fx", "target >= 1.85x on 2 cores")
campaign_ratio("campaign_runs_per_s_bullet", "paper case 1 Monte Carlo, Bullet, 2 workers",
               r"Bullet +\d+ runs.* with 2 workers in [0-9.]+ s: ([0-9.]+) runs/s", None, "%.2f runs/s", "20 s runs")
campaign_ratio("campaign_runs_per_s_closed_form", "paper case 1 Monte Carlo, closed form, 2 workers",
               r"closed +\d+ runs.* with 2 workers in [0-9.]+ s: ([0-9.]+) runs/s", None, "%.2f runs/s", "20 s runs")
campaign_ratio("campaign_search_runs_per_point", "boundary search to 1 % of its bracket, runs per point",
               r"search to 1 % of the bracket: (\d+) runs per point", None, "%.0f",
               "a campaign search axis (LQR force gain, closed form), against 101 for a grid of the same resolution; "
               "target <= 10")
for scenario, entry in rtf.items():
    key = "real_time_factor_" + scenario
    if entry:
        report["ratios"][key] = {"title": "real-time factor, " + scenario, "value": entry["median"]}
        lines.append("| real-time factor, `%s` (20 s, no video) | %.0fx (median of %d runs of `cartpole run`) |"
                     % (scenario, entry["median"], entry["runs"]))
    else:
        report["ratios"][key] = {"title": "real-time factor, " + scenario, "value": None}
        lines.append("| real-time factor, `%s` | not measured (cartpole missing or the run failed) |" % scenario)

for name in sorted(counters):
    if counters[name].get("real_time_factor"):
        value = counters[name]["real_time_factor"]
        report["ratios"]["real_time_factor_" + name] = {"title": "real-time factor, " + name, "value": value}
        lines.append("| real-time factor, %s (Google Benchmark, CPU time) | %.0fx |" % (name, value))

# Issue 25's targets, each a ratio of two benchmarks of this run (bench ns/step: smaller is faster).
lines += ["", "## Issue 25 targets", ""]
report["targets"] = {}
def target(key, title, faster, slower, bound, at_least, meaning):
    """speed ratio bench[slower]/bench[faster] when at_least, else cost ratio bench[faster]/bench[slower]."""
    entry = {"title": title, "bound": bound, "at_least": at_least, "value": None, "met": None}
    if faster in bench and slower in bench:
        value = bench[slower] / bench[faster] if at_least else bench[faster] / bench[slower]
        entry.update(value=value, met=value >= bound if at_least else value <= bound)
        lines.append("- %s: %.2fx (target %s %.2fx): **%s** — %s; %s %.0f, %s %.0f %s" % (
            title, value, ">=" if at_least else "<=", bound, "met" if entry["met"] else "NOT met", meaning,
            faster, bench[faster], slower, bench[slower], per[faster]))
    else:
        missing = [name for name in (faster, slower) if name not in bench]
        lines.append("- %s: not measured (no benchmark %s)" % (title, ", ".join(missing)))
    report["targets"][key] = entry
target("semi_implicit_direct_vs_world", "semi-implicit without the world (direct / world-pipeline steps per s)",
       "BM_BulletSemiImplicit", "BM_BulletSemiImplicitWorld", 2.0, True, "plant_step_bench, Table 1 model")
target("damped_frictional_vs_frictionless_rk4", "joint dynamics without wasted work (damped, frictional / frictionless RK4 steps per s)",
       "BM_BulletRk4", "BM_BulletRk4DampedFrictional", 0.9, True,
       "plant_step_bench, cart damping 0.5, friction 0.2, pole damping 0.002")
target("closed_loop_overhead_rk4", "closed-loop overhead, RK4 (loop / raw step cost)",
       "BM_ClosedLoopBulletRk4", "BM_RawBulletRk4", 1.25, False, "closed_loop_bench")
target("closed_loop_overhead_semi_implicit", "closed-loop overhead, semi-implicit (loop / raw step cost)",
       "BM_ClosedLoopBulletSemiImplicit", "BM_RawBulletSemiImplicit", 1.25, False, "closed_loop_bench")
# What the closed-loop overhead is made of, same run: the loop with the stateless PD baseline in
# place of PCT-RBFN (sensors, actuator, disturbance, tape, without the paper's controller), and
# PCT-RBFN's own cost per step (the two loops' difference) against the budget the target leaves.
report["closed_loop_parts"] = {}
for integrator, key in (("Rk4", "rk4"), ("SemiImplicit", "semi_implicit")):
    raw_step, loop, pd_loop = ("BM_RawBullet" + integrator, "BM_ClosedLoopBullet" + integrator,
                               "BM_ClosedLoopBullet" + integrator + "Pd")
    if not all(name in bench for name in (raw_step, loop, pd_loop)):
        lines.append("- closed-loop overhead, %s, in parts: not measured (no %s)" % (
            key, ", ".join(n for n in (raw_step, loop, pd_loop) if n not in bench)))
        continue
    controller = bench[loop] - bench[pd_loop]
    budget = 0.25 * bench[raw_step]
    parts = {"pd_loop_vs_raw": bench[pd_loop] / bench[raw_step], "pct_rbfn_ns_per_step": controller,
             "budget_ns_per_step": budget, "loop_without_controller_ns_per_step": bench[pd_loop] - bench[raw_step]}
    report["closed_loop_parts"][key] = parts
    lines.append("- closed-loop overhead, %s, in parts: the loop with the PD baseline in place of PCT-RBFN %.2fx "
                 "(%.0f ns/step over the raw step); PCT-RBFN's update %.0f ns/step = %.2fx of the raw step, "
                 "of the %.0f ns/step (0.25x) the target leaves for the whole loop%s" % (
                     key, parts["pd_loop_vs_raw"], parts["loop_without_controller_ns_per_step"], controller,
                     controller / bench[raw_step], budget,
                     ": the controller alone is over the budget" if controller > budget else ""))
# Targets that plain benchmark programs print themselves ("target <what>: <value>: met/NOT met").
for path in sorted(glob.glob(os.path.join(raw, "*.txt"))):
    for match in re.finditer(r"^target (.+)$", open(path).read(), re.M):
        lines.append("- %s (%s)" % (match.group(1), os.path.basename(path)[:-4]))

# cartpole vs the anchors on this machine: the same 1 ms cart-pole step, per second of CPU.
anchor_path = os.path.join(raw, "python_cartpole_anchor.json")
anchor = json.load(open(anchor_path)) if os.path.exists(anchor_path) else {}
python_euler, python_rk4 = anchor.get("euler_steps_per_s"), anchor.get("rk4_steps_per_s")
lines += ["", "## cartpole vs the anchors on this machine", "",
          "Steps per second of CPU time; the last column divides by the pure-Python step of the same order "
          "(RK4 rows by the Python RK4, first-order rows by the Python Euler step).", "",
          "| plant step (1 ms, Table 1 cart-pole) | steps/s | vs pure Python, same order | source |", "|---|---|---|---|"]
report["anchors"] = {}
def anchor_row(title, steps_per_s, source, measured):
    reference = python_rk4 if "RK4" in title else python_euler
    vs = "%.2fx" % (steps_per_s / reference) if steps_per_s and reference else "n/a"
    shown = ("%.0f" % steps_per_s) if isinstance(steps_per_s, float) else (steps_per_s or "not measured")
    lines.append("| %s | %s | %s | %s |" % (title, shown, vs, source))
    report["anchors"][title] = {"steps_per_s": steps_per_s, "source": source, "measured_here": measured}
def bench_rate(name):
    return 1e9 / bench[name] if name in bench else None
anchor_row("cartpole, Bullet RK4 (direct step)", bench_rate("BM_BulletRk4"), "plant_step_bench, this run", True)
anchor_row("cartpole, Bullet semi-implicit (direct step)", bench_rate("BM_BulletSemiImplicit"), "plant_step_bench, this run", True)
anchor_row("cartpole, Bullet semi-implicit (world pipeline)", bench_rate("BM_BulletSemiImplicitWorld"), "plant_step_bench, this run", True)
anchor_row("cartpole, closed form RK4", bench_rate("BM_AnalyticRk4"), "plant_step_bench, this run", True)
anchor_row("cartpole, closed loop (Bullet RK4, sensors, PCT-RBFN, tape)", bench_rate("BM_ClosedLoopBulletRk4"),
           "closed_loop_bench, this run", True)
anchor_row("pure Python, gym CartPole equations, Euler", python_euler,
           "python3 %s, timed by this script in this run" % anchor.get("python", "?"), True)
anchor_row("pure Python, gym CartPole equations, RK4", anchor.get("rk4_steps_per_s"),
           "python3 %s, timed by this script in this run" % anchor.get("python", "?"), True)
for title, figure in (("MuJoCo (native), RK4", "about 430000"), ("MuJoCo (native), Euler", "about 1300000-1500000")):
    lines.append("| %s | %s | n/a | quoted, not measured here (no MuJoCo on this machine): issue 25, "
                 "\"native MuJoCo measured on a 2-core machine of this kind\" |" % (title, figure))
    report["anchors"][title] = {"steps_per_s": figure, "source": "quoted from issue 25", "measured_here": False}

lines += ["", "## All benchmarks", "", "| benchmark | executable | time | unit |", "|---|---|---|---|"]
for name in sorted(bench):
    lines.append("| %s | %s | %.1f | %s |" % (name, sources[name], bench[name], per[name]))
if not bench:
    lines.append("| (none measured) | | |")
status = open(os.path.join(raw, "status.txt")).read().split("\n") if os.path.exists(os.path.join(raw, "status.txt")) else []
lines += ["", "## Build and run status", ""] + ["- " + s for s in status if s]
for path in sorted(glob.glob(os.path.join(raw, "*.txt"))):
    if os.path.basename(path) == "status.txt":
        continue
    lines += ["", "## Output of %s" % os.path.basename(path)[:-4], "", "```", open(path).read().rstrip()[-6000:], "```"]
report["status"] = [s for s in status if s]
report["benchmarks"] = {n: {"value": bench[n], "unit": per[n], "executable": sources[n]} for n in sorted(bench)}

def write(path, text):  # atomically, like the simulator's outputs
    tmp = path + ".tmp"
    open(tmp, "w").write(text)
    os.replace(tmp, path)

write(os.path.join(out, "report.json"), json.dumps(report, indent=2) + "\n")
write(os.path.join(out, "REPORT.md"), "\n".join(lines) + "\n")
print("\n".join(lines[:lines.index("## All benchmarks")]))
print("bench_report: wrote %s/REPORT.md and report.json" % out)
PY
