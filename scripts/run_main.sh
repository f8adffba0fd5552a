#!/usr/bin/env bash
# The main job: the paper's disturbed scenario (case 2) end to end on the Bullet plant.
# Installs what is missing, builds and installs cartpole (scripts/install.sh: `cartpole` on PATH,
# under /usr/local), prints the model's import audit, runs paper_case2 with video and plots, checks
# its metrics against the golden built from controller.md's reference table, and writes everything
# to out/paper_case2/ (or the directory given as $1). The commands below are the README's.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/paper_case2}"
scripts/setup.sh
scripts/install.sh
hash -r  # a cartpole found on PATH before the install is forgotten
echo "== import audit of models/cartpole.urdf"
cartpole check-model models/cartpole.urdf
echo
echo "== paper case 2 (Bullet plant): scenarios/paper_case2.yaml"
cartpole run scenarios/paper_case2.yaml --out "$out" --video --plots \
  --check tests/golden/paper_case2_bullet.json
echo
echo "outputs in $out/"
ls -l "$out"
