// The readers of a scenario file's sections, each beside what it reads (one file each); the
// scenario reader (scenario.cc) calls them in the file's order. Private to src/scenario/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "src/config/yaml_reader.h"
#include "src/scenario/scenario.h"

namespace cartpole {

class ScenarioSource;
struct RunLayout;

// The whole file (scenario.cc): `overrides` applied to a copy of the source's document, every
// section read and resolved; `layout` receives the run's layout, computed once.
Scenario read_scenario(const ScenarioSource& source, const std::vector<std::string>& overrides, RunLayout& layout);

// A number that must also be finite (Domain admits .inf, which means "unlimited" for some keys).
double finite_number(YamlReader& r, const std::string& key, double default_value, Domain domain,
                     const std::string& unit);
// The same, read only when given (the caller checks has()).
double given_finite_number(YamlReader& r, const std::string& key, Domain domain, const std::string& unit);

// sensors: the four channels (sensor_section.cc).
SensorsConfig read_sensors_section(YamlReader& root, double duration, double dt);

// disturbances: each entry read by its kind, its schedule on whole steps and inside the run
// (disturbance_section.cc). `listed` is the section as the file (with --set) gives it.
std::vector<DisturbanceSpec> read_disturbances_section(YamlReader& root, const YAML::Node& listed,
                                                       YAML::Node resolved, double duration, double dt,
                                                       bool duration_from_command_line);

// model_overrides (model_overrides_section.cc). Reads and records; apply_model_overrides()
// validates against the model.
ModelOverrides read_model_overrides(YamlReader& root);

// controller: type, rate, nominal and the type's own fields, validated into s.controller
// (controller_section.cc). Needs s.model, s.dt and s.gravity.
void read_controller_section(YamlReader& root, Scenario& s, const ScenarioSource& source);

// outputs (with video) and package_paths (outputs_section.cc).
std::vector<std::string> read_package_paths(YamlReader& r, const std::string& scenario_path);
OutputSettings read_outputs_section(YamlReader& root);

// Where the checks of the run's start point to (start_state_checks.cc).
struct StartWhere {
  std::string x, theta, fall_angle;
};
// A start past the fall angle, off the track or outside the pole joint's limits is refused.
// `enforces_joint_limits`: the engine stops the pole at its joint limits (PlantEngine).
void require_start_inside_limits(const Scenario& s, const StartWhere& where, bool enforces_joint_limits);

// A count in full below 1e15, in scientific notation above (tape_budget.cc).
std::string count_text(double value, int decimals = 0);

}  // namespace cartpole
