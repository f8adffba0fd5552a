// `cartpole run SCENARIO --out DIR [--set key=value ...] [--quiet]`: runs a scenario and writes
// its run directory. Exit code 0 when the run completed, 3 when it ended early (fell, diverged,
// track_limit, interrupted: the outputs are still written), 1 on bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_run_command(CLI::App& app);

}  // namespace cartpole
