// Builds the controller a scenario names, from its parameters, through each controller's field
// table (controllers/config_field.h). The control period comes from controller.rate_hz, never
// from a parameter. Every field's resolved value is written into `resolved` (the scenario's
// controller section), so the run's resolved scenario lists the whole configuration.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "src/scenario/scenario.h"

namespace cartpole {

// Returns null for type "none" (zero force). Throws cartpole::Error naming the scenario key.
std::unique_ptr<Controller> make_controller(const Scenario& scenario, YAML::Node resolved);

}  // namespace cartpole
