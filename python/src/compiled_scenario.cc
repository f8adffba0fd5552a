#include "python/src/compiled_scenario.h"

namespace cartpole {

std::shared_ptr<const Scenario> compile_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  return std::make_shared<const Scenario>(load_scenario(path, overrides));
}

ScenarioRun run_compiled_scenario(const Scenario& scenario, Controller* controller, const std::atomic<bool>* interrupt,
                                  const std::function<void(double)>& progress) {
  return run_scenario(scenario, controller, RunStateOptions{}, interrupt, progress);
}

}  // namespace cartpole
