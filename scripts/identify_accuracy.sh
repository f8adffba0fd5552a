#!/usr/bin/env bash
# The accuracy of `cartpole identify` over noise seeds (docs/identification.md, "Measured"): the
# acceptance rig of issue 21 (bench/identify_rig.yaml, 20 s at 1 kHz on Bullet, LQR + PRBS, a true
# model the identifier is not told, quantization, noise, a 2 ms delay, Coulomb friction) recorded
# with seeds 1..SEEDS and identified from models/cartpole.urdf with the default fit and the delay
# searched, by bench/identify_bench: per quantity how often the truth lies inside its 95 % interval,
# how often within issue 21's bound, the relative errors, the delays found, seed 1's timing, and
# a "target ..." line each saying met or NOT met.
# Usage: [SEEDS=20] [BENCH=build/ci/bench/identify_bench] scripts/identify_accuracy.sh [identify_bench options]
#        (e.g. --prbs 8,0.1, --set plant.engine=analytic, --keep DIR)
set -euo pipefail
cd "$(dirname "$0")/.."
bench=${BENCH:-build/ci/bench/identify_bench}
if [ ! -x "$bench" ]; then
  echo "identify_accuracy: $bench not found: build it with cmake --build build/ci --target identify_bench" >&2
  exit 1
fi
exec "$bench" --seeds "${SEEDS:-20}" "$@"
