// One run of a scenario, end to end: load the model, build the plant, sensors, controller,
// actuator and disturbances the scenario names, simulate, and compute the balance metrics.
// write_run_outputs() then writes the run directory. The CLI and the tests share this path.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cartpole/metrics/balance_metrics.h"
#include "cartpole/model/model_description.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/simulator.h"

namespace cartpole {

struct ScenarioRun {
  Scenario scenario;
  ModelDescription model;
  std::string plant_label;  // "bullet (rk4)", "analytic (rk4)"
  RunResult result;
  BalanceMetrics metrics;
  std::vector<std::string> disturbance_labels;
  std::vector<DisturbanceDrawing> disturbance_drawings;  // for the video
  std::string controller_type;            // Controller::type() of the controller that ran
  bool controller_from_scenario = false;  // false: the caller's object (scenario.yaml then says so)
  double wall_time = 0.0;  // s spent simulating
};

// Runs the scenario with the controller it names (built fresh from scenario.controller).
ScenarioRun run_scenario(Scenario scenario, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(double)>& progress = {});

// Runs the scenario with a controller the caller provides instead (reset before the run; the
// scenario's own controller section still sets the control rate). For validating a controller
// object without registering it.
ScenarioRun run_scenario(Scenario scenario, Controller& controller, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(double)>& progress = {});

// Writes DIR/telemetry.csv, metrics.json, run.json, scenario.yaml (the resolved scenario, naming
// the model copy) and model/ (the model and its meshes, SHA-256 in run.json:
// cartpole/io/run_model_files.h), each atomically, so DIR can be moved and still rendered, plotted
// and re-run. Creates DIR. Throws cartpole::Error naming the path on failure.
void write_run_outputs(const ScenarioRun& run, const std::string& directory);

}  // namespace cartpole
