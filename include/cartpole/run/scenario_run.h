// One run of a scenario, end to end: load the model, build the plant, sensors, controller,
// actuator and disturbances the scenario names, simulate, and compute the balance metrics.
// write_run_outputs() then writes the run directory. The CLI and the tests share this path.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/core/disturbance_drawing.h"
#include "cartpole/core/tape.h"
#include "cartpole/core/tape.h"
#include "cartpole/metrics/balance_metrics.h"
#include "cartpole/model/model_description.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "cartpole/sim/run_state.h"

namespace cartpole {

// A run state file a run continued from or saved (run.json records it under "run_state").
struct RunStateFileUse {
  std::string file;
  std::string sha256;  // of the file's bytes
  long long step = 0;  // t = step · dt
  double time = 0.0;   // s
  std::string origin;  // continued from: the scenario and plant the state was taken from
};

struct ScenarioRun {
  CompiledScenario scenario;  // what ran (run.scenario->field in the library's own code)
  ModelDescription model;
  std::string plant_label;  // "bullet (rk4)", "analytic (rk4)"
  RunResult result;
  BalanceMetrics metrics;
  std::vector<std::string> disturbance_labels;
  std::vector<DisturbanceDrawing> disturbance_drawings;  // for the video
  std::string controller_type;            // Controller::type() of the controller that ran
  bool controller_from_scenario = false;  // false: the caller's object (scenario.yaml then says so)
  // The tape streamed (scenario.stream_tape): result.tape holds the last chunk only; the metrics
  // are of the whole run, and the rows went to run_scenario's `on_rows`.
  bool streamed = false;
  double wall_time = 0.0;  // s spent simulating
  std::optional<RunStateFileUse> continued_from;  // the tape and metrics start at its time
  std::vector<RunStateFileUse> saved_states;
};

// Run states of a run (RunState, cartpole/sim/run_state.h): continue from one instead of the
// scenario's initial state, and/or capture some at given steps.
struct RunStateOptions {
  const RunState* from = nullptr;  // set: the run continues from it (Simulator::run_from)
  StateCapture capture;
};

// Rows of a streamed run, in chunks of kStreamChunkRows (every row once, in order).
using RowSink = std::function<void(const Tape&)>;
inline constexpr size_t kStreamChunkRows = size_t{1} << 16;

// Runs a compiled scenario: with the controller it names (built fresh from its recipe) when
// `controller` is null, else with the caller's (reset before the run; the scenario's controller
// section still sets the control rate), from its initial state or a RunState (`states`). A
// scenario with stream_tape hands its rows to `on_rows` as it runs (telemetry written as it
// goes). Throws cartpole::Error when a state cannot be captured or continued from (naming why).
// Safe to call from several threads on one compiled scenario.
ScenarioRun run_scenario(const CompiledScenario& scenario, Controller* controller = nullptr,
                         const RunStateOptions& states = {}, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(double)>& progress = {}, const RowSink& on_rows = {});

// The overloads below take a Scenario built or edited in code (compile_scenario(Scenario)).
// Runs the scenario with the controller it names.
ScenarioRun run_scenario(Scenario scenario, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(double)>& progress = {}, const RowSink& on_rows = {});

// Runs the scenario with a controller the caller provides instead (reset before the run; the
// scenario's own controller section still sets the control rate). For validating a controller
// object without registering it.
ScenarioRun run_scenario(Scenario scenario, Controller& controller, const std::atomic<bool>* interrupt = nullptr,
                         const std::function<void(double)>& progress = {}, const RowSink& on_rows = {});

// Either of the above with run states: the scenario's own controller when `controller` is null.
// Throws cartpole::Error when a state cannot be captured or continued from (naming why).
ScenarioRun run_scenario(Scenario scenario, Controller* controller, const RunStateOptions& states,
                         const std::atomic<bool>* interrupt = nullptr, const std::function<void(double)>& progress = {},
                         const RowSink& on_rows = {});

// Writes DIR/telemetry.csv, metrics.json, run.json, scenario.yaml (the resolved scenario, naming
// the model copy) and model/ (the model and its meshes, SHA-256 in run.json:
// src/io/run_model_files.h), each atomically, so DIR can be moved and still rendered, plotted
// and re-run. Creates DIR. Throws cartpole::Error naming the path on failure. A streamed run's
// telemetry.csv is the caller's (StreamedTelemetry below); without it the directory has none and
// run.json says why.
void write_run_outputs(const ScenarioRun& run, const std::string& directory);

// DIR/telemetry.csv of a streamed run, written while it runs: rows() is the RowSink to give
// run_scenario; commit() after the run moves the finished file into place. Destroyed without
// commit() (an error), no file is left. The directory must exist.
class StreamedTelemetry {
 public:
  StreamedTelemetry(const CompiledScenario& scenario, const std::string& directory);
  RowSink rows();
  void commit();

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace cartpole
