#!/usr/bin/env bash
# The held-out check of `cartpole identify` over noise seeds (docs/identification.md, "Worked
# example"): for seeds 1..SEEDS, records tests/data/identify/excited_rig.yaml (the designed chirp on
# a rig whose truth the identifier is not told) with seed s and s + 100, fits the first from
# models/cartpole.urdf (pole mass fixed at the URDF's 0.2 kg, delay fixed at 2 steps) and holds out
# the second, and prints the combinations' errors and the held-out prediction errors over 2 s.
# Usage: [SEEDS=5] [CARTPOLE=build/ci/src/app/cartpole] scripts/identify_holdout.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
cartpole=${CARTPOLE:-build/ci/src/app/cartpole}
seeds=${SEEDS:-5}
work=${1:-$(mktemp -d)}
mkdir -p "$work"
for seed in $(seq 1 "$seeds"); do
  rm -rf "$work/rig$seed" "$work/held$seed" "$work/fit$seed"
  "$cartpole" run tests/data/identify/excited_rig.yaml --set "seed=$seed" --quiet --out "$work/rig$seed" >/dev/null
  "$cartpole" run tests/data/identify/excited_rig.yaml --set "seed=$((seed + 100))" --quiet --out "$work/held$seed" >/dev/null
  "$cartpole" identify --model models/cartpole.urdf --log "$work/rig$seed" --holdout "$work/held$seed" \
    --fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping --fit cart.friction \
    --fix pole.mass=0.2 --fix input.delay=2 --out "$work/fit$seed" >/dev/null
done
SEEDS=$seeds WORK=$work python3 - <<'PY'
import json, os
combinations = {"M + m": 0.9, "m·l": 0.2 * 0.45, "J + m·l²": 0.012 + 0.2 * 0.45 ** 2}
n, work = int(os.environ["SEEDS"]), os.environ["WORK"]
print("| seed | M + m error | m·l error | J + m·l² error | held-out RMS θ fitted / true / given [rad] | ratio θ | ratio x |")
print("|---|---|---|---|---|---|---|")
for s in range(1, n + 1):
    fit = json.load(open(f"{work}/fit{s}/fit.json"))
    errors = {c["name"]: 100 * (c["value"] - combinations[c["name"]]) / combinations[c["name"]] for c in fit["combinations"]}
    h = fit["holdout"][0]
    print(f"| {s} | {errors['M + m']:+.2f} % | {errors['m·l']:+.2f} % | {errors['J + m·l²']:+.2f} % | "
          f"{h['fitted']['rms_theta']:.4f} / {h['true_model']['rms_theta']:.4f} / {h['given_model']['rms_theta']:.3f} | "
          f"{h['ratio_fitted_to_true']['theta']:.2f} | {h['ratio_fitted_to_true']['x']:.2f} |")
PY
