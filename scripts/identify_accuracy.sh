#!/usr/bin/env bash
# The accuracy of `cartpole identify` over noise seeds (docs/identification.md, "Measured"): records
# tests/data/identify/simulated_rig.yaml with seeds 1..SEEDS, identifies each run directory from
# models/cartpole.urdf (delay searched over 0..4 steps, pole mass fixed at the URDF's 0.2 kg), and
# prints per parameter and combination how often the truth lies inside the reported 95 % interval,
# the relative errors, the delays found, the CPU time of each identify, and the Bullet replay error.
# Usage: [SEEDS=10] [CARTPOLE=build/ci/src/app/cartpole] scripts/identify_accuracy.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
cartpole=${CARTPOLE:-build/ci/src/app/cartpole}
seeds=${SEEDS:-10}
work=${1:-$(mktemp -d)}
mkdir -p "$work"
for seed in $(seq 1 "$seeds"); do
  rm -rf "$work/rig$seed" "$work/fit$seed"
  "$cartpole" run tests/data/identify/simulated_rig.yaml --set "seed=$seed" --quiet --out "$work/rig$seed" >/dev/null
  start=$(date +%s.%N)
  /usr/bin/env time -f "%U" -o "$work/time$seed" "$cartpole" identify --model models/cartpole.urdf --log "$work/rig$seed" \
    --fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping --fit cart.friction \
    --fit input.delay --max-delay-steps 4 --fix pole.mass=0.2 --out "$work/fit$seed" >/dev/null
done
SEEDS=$seeds WORK=$work python3 - <<'PY'
import json, os
truth = {"cart.mass": 0.7, "pole.com": 0.45, "pole.inertia": 0.012, "cart.damping": 0.4, "pole.damping": 0.003,
         "cart.friction": 0.1}
combinations = {"M + m": 0.9, "m·l": 0.2 * 0.45, "J + m·l²": 0.012 + 0.2 * 0.45 ** 2}
n, work = int(os.environ["SEEDS"]), os.environ["WORK"]
inside = {k: 0 for k in list(truth) + list(combinations)}
errors = {k: [] for k in inside}
delays, seconds, replay = [], [], []
for s in range(1, n + 1):
    fit = json.load(open(f"{work}/fit{s}/fit.json"))
    delays.append(fit["delay"]["steps"])
    seconds.append(float(open(f"{work}/time{s}").read().split()[-1]))
    rows = [(p["key"], p) for p in fit["parameters"] if p["key"] in truth]
    rows += [(c["name"], c) for c in fit["combinations"]]
    for key, p in rows:
        t = truth.get(key, combinations.get(key))
        lo, hi = p["interval_95"]
        inside[key] += lo <= t <= hi
        errors[key].append(abs(p["value"] - t) / t)
    e = fit["experiments"][0]
    replay.append((e["bullet_replay_fitted"]["rms_theta"], e["bullet_replay_given_model"]["rms_theta"]))
print("| quantity | truth | inside its 95 % interval | mean relative error | max relative error |")
print("|---|---|---|---|---|")
for key in inside:
    t = truth.get(key, combinations.get(key))
    print(f"| {key} | {t:g} | {inside[key]}/{n} | {100 * sum(errors[key]) / n:.2f} % | {100 * max(errors[key]):.2f} % |")
print(f"\ndelay found (steps, truth 2): {delays}")
print(f"identify CPU seconds per run: min {min(seconds):.1f}, max {max(seconds):.1f}")
print(f"Bullet replay RMS theta over 1 s windows: fitted model at most {max(r[0] for r in replay):.3g} rad, "
      f"the URDF as given at least {min(r[1] for r in replay):.3g} rad")
PY
