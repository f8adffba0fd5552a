// The Python module's one door to the scenario core: compiling (with overrides) and running. Every
// binding goes through these two functions, so a change of the core's API is one edit here.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/run/scenario_run.h"
#include "cartpole/scenario/compiled_scenario.h"

namespace cartpole {

// The scenario file at `path` with "dotted.key=value" overrides (the CLI's --set), validated and
// compiled. Throws cartpole::Error naming the file, the key, what was expected and what was found.
CompiledScenario compile_scenario_file(const std::string& path, const std::vector<std::string>& overrides);

// One run of `scenario`: with its own controller when `controller` is null. `interrupt` is polled
// each step, `progress` called about every 1 % of the run; a streamed run's rows go to `on_rows`.
ScenarioRun run_compiled_scenario(const CompiledScenario& scenario, Controller* controller,
                                  const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                                  const RowSink& on_rows);

}  // namespace cartpole
