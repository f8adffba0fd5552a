#include "cartpole/run/scenario_run.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/io/atomic_file.h"
#include "src/io/model_conventions_json.h"
#include "src/io/run_report.h"
#include "src/io/telemetry_csv.h"
#include "cartpole/model/urdf_loader.h"
#include "cartpole/core/name_lists.h"
#include "src/run/run_directory.h"
#include "src/scenario/scenario.h"
#include "src/sim/simulator.h"

namespace cartpole {
ScenarioRun run_scenario(Scenario scenario, const std::atomic<bool>* interrupt,
                         const std::function<void(double)>& progress, const RowSink& on_rows) {
  return run_scenario(std::move(scenario), nullptr, RunStateOptions{}, interrupt, progress, on_rows);
}

ScenarioRun run_scenario(Scenario scenario, Controller& controller, const std::atomic<bool>* interrupt,
                         const std::function<void(double)>& progress, const RowSink& on_rows) {
  return run_scenario(std::move(scenario), &controller, RunStateOptions{}, interrupt, progress, on_rows);
}

ScenarioRun run_scenario(Scenario scenario, Controller* caller_controller, const RunStateOptions& states,
                         const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                         const RowSink& on_rows) {
  return run_scenario(compile_scenario(std::move(scenario)), caller_controller, states, interrupt, progress, on_rows);
}

ScenarioRun run_scenario(const CompiledScenario& compiled, Controller* caller_controller, const RunStateOptions& states,
                         const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                         const RowSink& on_rows) {
  const Scenario& scenario = compiled.scenario();
  std::unique_ptr<Controller> own_controller;
  if (caller_controller == nullptr) own_controller = scenario.controller->make();
  Controller& controller = caller_controller != nullptr ? *caller_controller : *own_controller;
  ScenarioRun run;
  run.controller_from_scenario = caller_controller == nullptr;
  run.model = scenario.model;  // model_overrides applied
  const Eigen::Vector3d gravity_W(0.0, 0.0, -scenario.gravity);

  PlantSettings plant_settings;
  plant_settings.dt = scenario.dt;
  plant_settings.gravity_W = gravity_W;
  const std::unique_ptr<Plant> plant = scenario.plant->make(run.model, plant_settings);
  run.plant_label = scenario.plant->label();

  Sensors sensors(scenario.sensors, scenario.dt, scenario.seed);
  Actuator actuator(scenario.actuator);
  const Disturbances disturbances(scenario.disturbances, run.model, gravity_W);
  run.disturbance_labels = disturbances.labels();
  run.disturbance_drawings = disturbances.drawings();

  SimulationConfig sim;
  sim.duration = scenario.duration;
  sim.control_steps = scenario.control_steps;
  sim.fall_angle = scenario.fall_angle;
  sim.track_margin = scenario.track_margin;
  sim.track_lower = run.model.track_lower();
  sim.track_upper = run.model.track_upper();

  run.streamed = scenario.stream_tape;
  if (run.streamed) sim.chunk_rows = kStreamChunkRows;
  Simulator simulator(*plant, sensors, controller, actuator, disturbances, sim);
  if (!states.capture.steps.empty()) simulator.capture_states(states.capture);
  auto simulate = [&](const std::function<void(const Tape&)>& rows) {
    return states.from != nullptr ? simulator.run_from(*states.from, interrupt, progress, rows)
                                  : simulator.run(scenario.initial_state, interrupt, progress, rows);
  };
  const auto start = std::chrono::steady_clock::now();
  if (run.streamed) {
    // The metrics see each chunk as it leaves the tape: constant memory for any duration.
    Tape layout = compiled.layout().empty_tape();
    if (caller_controller != nullptr) layout.controller_channels = controller.channel_names();
    BalanceMetricsAccumulator metrics(layout, scenario.metrics.settling_band, run.disturbance_labels);
    run.result = simulate([&](const Tape& chunk) {
      metrics.add_rows(chunk);
      if (on_rows) on_rows(chunk);
    });
    run.metrics = metrics.finish();
  } else {
    run.result = simulate({});
    run.metrics = compute_balance_metrics(run.result.tape, scenario.metrics.settling_band, run.disturbance_labels);
  }
  if (run.result.status != RunStatus::completed) run.metrics.forget_settling_of_an_early_end();
  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.controller_type = controller.type();
  run.scenario = compiled;
  return run;
}

void write_run_outputs(const ScenarioRun& run, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw Error(directory + ": cannot create the output directory: " + error.message());
  const std::filesystem::path dir(directory);

  // The directory carries its model, and its scenario.yaml names that copy, relative to itself,
  // so the directory can be moved or copied and still be rendered, plotted and re-run.
  const RunModelFiles model_files = copy_model_into_run_directory(run.model, directory);
  YAML::Node resolved_in_directory = YAML::Clone(run.scenario->resolved);
  resolved_in_directory["model"] = model_files.model.file;
  std::string controller_note;
  if (!run.controller_from_scenario) {
    // The caller's controller ran, not the one the scenario describes: say which, and that the
    // file re-runs only where that type is registered with its configuration.
    YAML::Node controller(YAML::NodeType::Map);
    controller["type"] = run.controller_type;
    controller["rate_hz"] = run.scenario->resolved["controller"]["rate_hz"];
    resolved_in_directory["controller"] = controller;
    controller_note = kObjectControllerNote + run.controller_type +
                      "' provided by the calling program; its configuration is not recorded here.\n";
  }
  YAML::Emitter resolved;
  resolved << resolved_in_directory;
  write_file_atomically((dir / "scenario.yaml").string(),
                        "# Fully resolved scenario of this run (every default written out).\n"
                        "# Re-run it exactly with: cartpole run scenario.yaml\n" + controller_note +
                            std::string(resolved.c_str()) + "\n");
  if (!run.streamed) {
    write_file_atomically((dir / "telemetry.csv").string(),
                          telemetry_csv(run.result.tape, run.scenario->outputs.telemetry_decimation));
  }
  write_file_atomically((dir / "metrics.json").string(), json_text(metrics_json(run.result, run.metrics)));
  Provenance provenance;
  provenance.scenario_name = run.scenario->name;
  provenance.scenario_file = run.scenario->file;
  provenance.plant = run.plant_label;
  provenance.engine = run.scenario->plant->provenance();
  provenance.seed = run.scenario->seed;
  provenance.sim_time = run.result.t_end;
  provenance.wall_time = run.wall_time;
  nlohmann::ordered_json run_json = provenance_json(provenance);
  record_run_model_files(model_files, run_json);
  record_model_conventions(run.model, run_json);
  if (run.streamed) {
    run_json["tape"] = {{"streamed", true},
                        {"chunk_rows", kStreamChunkRows},
                        {"why", "the tape would take " + std::to_string(static_cast<long long>(run.scenario->tape_bytes)) +
                                    " bytes in memory (outputs.streaming: " + run.scenario->outputs.streaming + ")"},
                        {"telemetry", std::filesystem::exists(dir / "telemetry.csv") ? "telemetry.csv, written as the run went"
                                                                                     : "not kept: the caller streamed no telemetry"}};
  }
  if (run.scenario->nominal.used) {
    // Which nominal the controller designed on, and how it differs from the plant.
    run_json["controller_nominal"] = {{"source", run.scenario->nominal.source},
                                      {"matches_plant", run.scenario->nominal.matches_plant()},
                                      {"parameters", run.scenario->nominal.summary_lines()}};
  }
  if (run.continued_from || !run.saved_states.empty()) {
    auto use_json = [](const RunStateFileUse& use) {
      nlohmann::ordered_json j = {{"file", use.file}, {"sha256", use.sha256}, {"step", use.step}, {"time", use.time}};
      if (!use.origin.empty()) j["origin"] = use.origin;
      return j;
    };
    nlohmann::ordered_json states = nlohmann::ordered_json::object();
    if (run.continued_from) {
      states["continued_from"] = use_json(*run.continued_from);
      states["note"] = "the run continued from this state: telemetry and metrics cover t >= " +
                       format_double(run.continued_from->time) + " s only";
    }
    if (!run.saved_states.empty()) {
      states["saved"] = nlohmann::ordered_json::array();
      for (const RunStateFileUse& use : run.saved_states) states["saved"].push_back(use_json(use));
    }
    run_json["run_state"] = states;
  }
  write_file_atomically((dir / "run.json").string(), json_text(run_json));
}

struct StreamedTelemetry::State {
  AtomicFileWriter file;
  TelemetryCsvWriter writer;
  State(const Scenario& scenario, const std::string& path, const Tape& layout)
      : file(path), writer(layout, scenario.outputs.telemetry_decimation, [this](const std::string& piece) { file.write(piece); }) {}
};

StreamedTelemetry::StreamedTelemetry(const CompiledScenario& scenario, const std::string& directory) {
  // The columns, as the run will have them (the simulator's order: disturbances, controller).
  state_ = std::make_shared<State>(scenario.scenario(), (std::filesystem::path(directory) / "telemetry.csv").string(),
                                   scenario.layout().empty_tape());
}

RowSink StreamedTelemetry::rows() {
  std::shared_ptr<State> state = state_;
  return [state](const Tape& chunk) { state->writer.add_rows(chunk); };
}

void StreamedTelemetry::commit() {
  state_->writer.finish();
  state_->file.commit();
}

}  // namespace cartpole
