// `cartpole plot RUN_DIR [--out DIR] [--size WxH] [--format png|svg]...`: the run's figures
// (src/plot/run_plots.h) from its telemetry.csv and scenario.yaml, into RUN_DIR/plots/ by default.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_plot_command(CLI::App& app);

}  // namespace cartpole
