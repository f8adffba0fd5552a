#include "cartpole/scenario/compiled_scenario.h"

#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "src/scenario/scenario_sections.h"
#include "src/scenario/scenario_source.h"
#include "src/scenario/scenario.h"

namespace cartpole {

CompiledScenario compile_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  CompiledScenario compiled;
  compiled.source_ = std::make_shared<const ScenarioSource>(file);
  auto layout = std::make_shared<RunLayout>();
  compiled.scenario_ = std::make_shared<const Scenario>(read_scenario(*compiled.source_, overrides, *layout));
  compiled.layout_ = std::move(layout);
  compiled.overrides_ = overrides;
  return compiled;
}

CompiledScenario CompiledScenario::with_overrides(const std::vector<std::string>& more) const {
  if (source_ == nullptr) {
    throw Error(scenario_->file + ": a scenario built in code has no file to apply --set overrides to");
  }
  CompiledScenario derived;
  derived.source_ = source_;
  derived.overrides_ = overrides_;
  derived.overrides_.insert(derived.overrides_.end(), more.begin(), more.end());
  auto layout = std::make_shared<RunLayout>();
  derived.scenario_ = std::make_shared<const Scenario>(read_scenario(*source_, derived.overrides_, *layout));
  derived.layout_ = std::move(layout);
  return derived;
}

CompiledScenario compile_scenario(Scenario scenario) {
  if (scenario.model.links.empty()) {
    scenario.model = load_model(scenario.model_path, {scenario.cart_joint, scenario.pole_joint});
  }
  CompiledScenario compiled;
  compiled.layout_ = std::make_shared<const RunLayout>(run_layout(scenario));
  compiled.scenario_ = std::make_shared<const Scenario>(std::move(scenario));
  return compiled;
}

const std::string& CompiledScenario::file() const { return scenario_->file; }
const std::string& CompiledScenario::name() const { return scenario_->name; }
double CompiledScenario::duration() const { return scenario_->duration; }
double CompiledScenario::dt() const { return scenario_->dt; }
std::uint64_t CompiledScenario::seed() const { return scenario_->seed; }
const std::string& CompiledScenario::controller_type() const { return scenario_->controller_type; }
const ModelDescription& CompiledScenario::model() const { return scenario_->model; }

std::string CompiledScenario::resolved_yaml() const {
  YAML::Emitter out;
  out << scenario_->resolved;
  return out.c_str();
}

}  // namespace cartpole
