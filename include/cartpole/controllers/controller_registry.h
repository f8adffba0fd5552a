// The controllers a scenario can name, one entry per type (architecture: one table per kind of
// extension, every consumer reads the table). An entry carries the type's name, a one-line
// description, its field table (names, units, defaults) and a `configure` function that turns the
// scenario's parameters into a validated ControllerRecipe when the scenario is loaded. Each run
// then builds a fresh controller from the recipe: nothing is parsed or looked up per step.
//
// Built-in types register themselves on first use of controller_registry(); code that uses
// cartpole as a library adds its own with controller_registry().add(...) before loading a
// scenario that names them. An unknown name is an error listing the registered ones.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/controllers/config_field.h"
#include "cartpole/controllers/controller.h"
#include "cartpole/core/parameters.h"
#include "cartpole/core/registry.h"

namespace cartpole {

// One `controller.<name>: <value>` entry of a scenario.
using ControllerParameter = Parameter;

// What configure() is told besides the parameters.
struct ControllerContext {
  double control_period = 1e-3;    // s, 1 / controller.rate_hz
  std::string scenario_file;       // for messages
  std::string scenario_directory;  // relative paths in parameters resolve against it
  // The nominal plant a model-based controller (ControllerType::uses_nominal) designs on. A
  // scenario always sets it, resolved in one place (resolve_controller_nominal(),
  // src/scenario/controller_nominal.h): from the scenario's model (with its model_overrides)
  // and gravity unless controller.nominal says otherwise. Controllers never see the model itself
  // (the include boundary): this is all they get of it. Unset (library use without a scenario):
  // the controller's own default (Table 1).
  std::optional<NominalCartPole> nominal;
  // The plant's own parameters (the scenario's model and gravity, reduced as for a nominal), for
  // every controller: not for its law, only to refuse settings the plant makes unstable (PCT-RBFN's
  // outer loop, docs/controller-extensions.md). Unset without a scenario.
  std::optional<NominalCartPole> plant;
};

// A validated controller configuration, made once per scenario load.
class ControllerRecipe {
 public:
  virtual ~ControllerRecipe() = default;
  // A new controller in its initial state. Throws cartpole::Error if it cannot be built.
  virtual std::unique_ptr<Controller> make() const = 0;
  // Every field with its resolved value, in table order (written to the resolved scenario).
  virtual std::vector<std::pair<std::string, std::string>> resolved_fields() const = 0;
  // Files every controller made from it reads (absolute paths): a plugin's shared library. What
  // identifies a campaign includes them (cartpole/campaign/campaign_file.h).
  virtual std::vector<std::string> input_files() const { return {}; }
};

struct ControllerType {
  std::string name;         // what `controller.type` says
  std::string description;  // one line
  std::vector<FieldInfo> fields;
  // True for a model-based controller: configure() takes its nominal plant from
  // ControllerContext::nominal, and the scenario accepts controller.nominal (and the flat nominal
  // keys controller.cart_mass, ...) for it. False: those keys are the controller's own business.
  bool uses_nominal = false;
  // Throws cartpole::Error naming the parameter's `where` for a bad or unknown parameter.
  std::function<std::shared_ptr<const ControllerRecipe>(const std::vector<ControllerParameter>&,
                                                        const ControllerContext&)>
      configure;
};

using ControllerRegistry = Registry<ControllerType>;

// The process-wide registry, with the built-in types (controllers/builtin_controllers.cc).
ControllerRegistry& controller_registry();

}  // namespace cartpole
