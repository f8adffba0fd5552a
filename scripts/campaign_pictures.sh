#!/usr/bin/env bash
# Runs the shipped campaigns (resuming what is already in out/campaigns/), copies one pass map of
# each from its report.html into docs/images/, and writes docs/campaign-results.md (the pass rates
# and statuses of every summary.json, and a pass table over each campaign's two mapped axes), for
# the README.
# Usage: scripts/campaign_pictures.sh [CARTPOLE_BINARY]   (default: cartpole on PATH)
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cartpole=${1:-cartpole}
cd "$top"
# campaign, then the two axis keys of the map to keep (as the report labels them)
maps=(
  "mismatch_pole model_overrides.links.pole.mass model_overrides.links.pole.com"
  "lab_noise model_overrides.joints.cart_slide.friction sensors.theta.delay"
  "track_starts disturbances[0].phi initial_state.theta"
  "track_noise_delay sensors.theta.noise_std sensors.theta.delay"
  "track_friction model_overrides.joints.cart_slide.friction controller"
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

python3 - docs/campaign-results.md "${maps[@]}" <<'PY'
# One section per campaign: what it is, the pass rate of each configuration (with its Wilson
# interval and the statuses), and the pass count over the two mapped axes, from campaign.sqlite.
import json, sqlite3, sys
target, entries = sys.argv[1], sys.argv[2:]
lines = ["# Campaign results", "",
         "Written by `scripts/campaign_pictures.sh` from out/campaigns/*/summary.json and campaign.sqlite; "
         "do not edit by hand. Each cell of a table is passed/runs at that pair of values (over the "
         "other axes).", ""]
for entry in entries:
    name, x_key, y_key = entry.split()
    out = f"out/campaigns/{name}"
    summary = json.load(open(f"{out}/summary.json", encoding="utf-8"))
    lines += [f"## {name}", "", summary.get("description", ""), "",
              f"Command: `cartpole campaign campaigns/{name}.yaml --out {out}`", "",
              "| configuration | runs | passed | pass rate | 95 % interval | statuses | eta_hat_peak median / max |",
              "|---|---|---|---|---|---|---|"]
    configurations = [c for c in ("base", "compare") if c in summary]
    for configuration in configurations:
        c = summary[configuration]
        low, high = c["pass_rate_95_wilson"]
        interval = f"{low:.3f}–{high:.3f}"
        statuses = ", ".join(f"{k} {v}" for k, v in sorted(c.get("statuses", {}).items()))
        eta = c.get("metrics", {}).get("eta_hat_peak", {})
        eta_text = f"{eta['median']:.3g} / {eta['max']:.3g}" if eta.get("count") else "n/a"
        lines.append(f"| {configuration} | {c['runs']} | {c['passed']} | {c['pass_rate']:.3f} | {interval} | {statuses} | {eta_text} |")
    lines.append("")
    db = sqlite3.connect(f"{out}/campaign.sqlite")
    for configuration in configurations:
        rows = db.execute(f'SELECT "vary.{x_key}", "vary.{y_key}", SUM(passed), COUNT(*) FROM runs '
                          "WHERE configuration = ? GROUP BY 1, 2", (configuration,)).fetchall()
        def order(values):
            try:
                return sorted(values, key=float)
            except ValueError:
                return sorted(values)
        xs, ys = order({r[0] for r in rows}), order({r[1] for r in rows})
        if max(len(xs), len(ys)) > 12:  # a random axis: every draw its own value; the map bins them
            lines += [f"{configuration}: random axes, see the pass map in its report.html", ""]
            continue
        def label(value):
            try:
                return f"{float(value):g}"
            except ValueError:
                return value.replace("|", "\\|")
        cell = {(r[0], r[1]): f"{r[2]}/{r[3]}" for r in rows}
        lines += [f"{configuration}: rows `{y_key}`, columns `{x_key}`", "",
                  "| | " + " | ".join(label(x) for x in xs) + " |", "|---" * (len(xs) + 1) + "|"]
        for y in ys:
            lines.append(f"| {label(y)} | " + " | ".join(cell.get((x, y), "") for x in xs) + " |")
        lines.append("")
open(target, "w", encoding="utf-8").write("\n".join(lines) + "\n")
print(f"{target}: {len(entries)} campaigns")
PY
