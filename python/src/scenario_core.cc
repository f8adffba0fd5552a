#include "python/src/scenario_core.h"

namespace cartpole {

CompiledScenario compile_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  return compile_scenario(path, overrides);
}

ScenarioRun run_compiled_scenario(const CompiledScenario& scenario, Controller* controller,
                                  const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                                  const RowSink& on_rows) {
  return run_scenario(scenario, controller, RunStateOptions{}, interrupt, progress, on_rows);
}

}  // namespace cartpole
