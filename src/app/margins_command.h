// `cartpole margins SCENARIO --out DIR [--only NAME...] [--tolerance T] [--workers N] [--set K=V...]
// [--bracket NAME=LOWER:UPPER...] [--pass status|decaying] [--prescan N]
// [--region A,B [--rays N] [--region-grid N] [--region-extent EA,EB]]`: the robustness margins of
// the scenario's controller on its plant, measured by boundary searches on the engine beside the
// linear prediction, and/or the region of attraction in the plane of two initial-state keys
// (docs/margins.md). Writes a table to stdout, DIR/summary.json and DIR/report.html.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_margins_command(CLI::App& app);

}  // namespace cartpole
