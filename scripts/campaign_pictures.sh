#!/usr/bin/env bash
# Runs the shipped campaigns (resuming what is already in out/campaigns/) and copies one pass map
# of each from its report.html into docs/images/, for the README.
# Usage: scripts/campaign_pictures.sh [CARTPOLE_BINARY]   (default: cartpole on PATH)
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cartpole=${1:-cartpole}
cd "$top"
# campaign, then the two axis keys of the map to keep (as the report labels them)
maps=(
  "mismatch_pole model_overrides.links.pole.mass model_overrides.links.pole.com"
  "lab_noise model_overrides.joints.cart_slide.friction sensors.theta.delay"
)
for entry in "${maps[@]}"; do
  read -r name x_key y_key <<< "$entry"
  out=out/campaigns/$name
  "$cartpole" campaign "campaigns/$name.yaml" --out "$out" --keep-telemetry none --no-report --quiet
  "$cartpole" campaign report "$out" --no-video
  python3 - "$out/report.html" "$x_key" "$y_key" "docs/images/${name}_pass_map" <<'PY'
import re, sys
html, x_key, y_key, stem = sys.argv[1:5]
text = open(html, encoding="utf-8").read()
maps = re.findall(r'<svg class="heatmap".*?</svg>', text, flags=re.S)
written = 0
for svg in maps:
    if x_key in svg and y_key in svg:
        label = re.search(r'aria-label="([a-z]+):', svg).group(1)
        with open(f"{stem}_{label}.svg", "w", encoding="utf-8") as f:
            f.write(svg + "\n")
        written += 1
if not written:
    sys.exit(f"{html}: no pass map over {x_key} and {y_key}")
print(f"{stem}_*.svg: {written} map(s)")
PY
done
