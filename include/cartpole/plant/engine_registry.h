// The plant engines a scenario can name (`plant.engine`), one entry per engine. An entry carries
// its name, a one-line description, the table of its own settings (the keys of the plant section
// besides `engine` and `dt`) and a configure function that validates them into a PlantRecipe when
// the scenario is loaded. The recipe builds a plant for each run, audits the engine settings for
// `cartpole check-model`, and states the engine's provenance for run.json.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/parameters.h"
#include "cartpole/core/registry.h"
#include "cartpole/model/model_description.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

// The physics steps every engine takes (a scenario's plant.dt, check-model --dt): below 1 ns the
// step is lost in the time's rounding, above 1 s it is no simulation of a balancing pole.
inline constexpr double kMinPhysicsStep = 1e-9;  // s
inline constexpr double kMaxPhysicsStep = 1.0;   // s

// What every engine is given, whatever its own settings.
struct PlantSettings {
  double dt = 1e-3;                           // s, physics step
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.8};  // m/s²
};

class PlantRecipe {
 public:
  virtual ~PlantRecipe() = default;
  // A plant of `model` at rest at the reference configuration. Throws cartpole::Error for a model
  // or settings the engine cannot take.
  virtual std::unique_ptr<Plant> make(const ModelDescription& model, const PlantSettings& settings) const = 0;
  // "bullet (rk4)": how run.json and messages name the plant.
  virtual std::string label() const = 0;
  // The engine's own settings with their resolved values (written to the resolved scenario).
  virtual std::vector<std::pair<std::string, std::string>> resolved_fields() const = 0;
  // What the engine does with the model and which of its defaults it overrides (check-model).
  virtual void print_audit(const ModelDescription& model, const PlantSettings& settings, std::ostream& out) const = 0;
  // Engine name/version/precision entries for run.json.
  virtual std::vector<std::pair<std::string, std::string>> provenance() const = 0;
};

struct PlantEngine {
  std::string name;
  std::string description;
  std::vector<FieldInfo> fields;
  // The engine stops a revolute pole at its joint limits (Bullet's joint limit constraint); one
  // that does not (the closed form) refuses a run whose pole can reach them.
  bool enforces_joint_limits = true;
  // Reads the engine's own settings (its field table, stated in `fields`) from the plant section
  // or a ParameterList; errors name the key where it was written. Keys outside `fields` never
  // reach configure: the scenario reader refuses them first.
  std::function<std::shared_ptr<const PlantRecipe>(FieldSource&)> configure;
};

using EngineRegistry = Registry<PlantEngine>;

// The process-wide registry with the built-in engines (src/plant/builtin_engines.cc).
EngineRegistry& engine_registry();

}  // namespace cartpole
