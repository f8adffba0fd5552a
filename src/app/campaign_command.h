// `cartpole campaign FILE --out DIR [--workers N] [--shard K/N] [--keep-telemetry none|failures|all]`
// runs a validation campaign in this process and writes DIR/campaign.sqlite and DIR/summary.json;
// rerun to resume. `cartpole campaign merge --out DIR SHARD_DIR...` combines shard databases;
// `cartpole campaign show DIR --run I [--compare]` prints run I's fully resolved scenario.
// Exit 0 when every run of this invocation finished, 3 when interrupted (rerun to resume), 1 on
// bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_campaign_command(CLI::App& app);

}  // namespace cartpole
