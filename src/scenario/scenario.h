// A scenario: everything a run needs, as typed data (docs/data-flow.md). compile_scenario()
// (cartpole/scenario/compiled_scenario.h) reads and validates a YAML file (with --set overrides),
// resolves every field, defaults included, and wraps the result with its RunLayout; `resolved` is
// the YAML written beside a run's outputs so the run can be reproduced exactly.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/controllers/controller_registry.h"
#include "cartpole/core/signals.h"
#include "src/core/video_settings.h"
#include "cartpole/model/model_description.h"
#include "src/model/model_overrides.h"
#include "cartpole/plant/engine_registry.h"
#include "src/scenario/controller_nominal.h"
#include "cartpole/sim/actuator.h"
#include "src/sim/disturbances.h"
#include "cartpole/sim/sensors.h"

namespace cartpole {

struct MetricSettings {
  double settling_band = 0.01;  // rad, absolute band of settling_time and recovery times
};

struct OutputSettings {
  int telemetry_decimation = 1;  // write every n-th tape row to telemetry.csv
  // auto: the tape streams to disk when it would exceed kStreamAboveTapeBytes in memory; always;
  // never (then a tape above kMaxTapeBytes is refused).
  std::string streaming = "auto";
  VideoSettings video;
};

// The member initializers are the scenario defaults: load_scenario() takes every default it
// writes into the resolved scenario from a default-constructed Scenario, so each lives here only.
struct Scenario {
  std::string file;  // the scenario file as given
  std::string name;
  std::string description;
  std::string model_path;  // absolute; the file names it relative to the scenario file's directory
  std::string cart_joint;  // empty: found by structure
  std::string pole_joint;
  // The model every part of the run uses: model_path loaded (with cart_joint/pole_joint), then
  // model_overrides applied and the cart-pole derived again. Empty in a hand-built Scenario:
  // compile_scenario(Scenario) then loads model_path.
  ModelDescription model;
  ModelOverrides model_overrides;  // as the scenario gives them (empty: none)
  // What the overrides changed, in order; model_override_audit_lines() formats them
  // ("link 'pole' mass 0.2 -> 0.3 kg (model_overrides)").
  std::vector<ModelOverrideChange> model_override_changes;

  std::string engine = "bullet";  // a name in engine_registry()
  std::shared_ptr<const PlantRecipe> plant;  // the engine with its own settings, validated at load
  double dt = 1e-3;          // s, physics step
  double gravity = 9.8;      // m/s², along −z of the world
  JointState initial_state;
  double duration = 0.0;     // s; required in a scenario file (no default)
  std::uint64_t seed = 0;    // required in a scenario file (no default)

  std::string controller_type;  // a name in controller_registry()
  double control_rate_hz = 1000.0;
  int control_steps = 1;        // physics steps per control period (1/(rate·dt), checked integral)
  // Validated at load time; builds a fresh controller for each run.
  std::shared_ptr<const ControllerRecipe> controller;
  // The nominal plant of a model-based controller (used = false for the others): which, from
  // where, and how it differs from the plant (src/scenario/controller_nominal.h).
  NominalReport nominal;

  SensorsConfig sensors;
  ActuatorConfig actuator;
  std::vector<DisturbanceSpec> disturbances;
  double fall_angle = 1.5;      // rad
  double track_margin = 5e-3;   // m
  MetricSettings metrics;
  OutputSettings outputs;
  double tape_bytes = 0.0;   // the tape's size in memory for the whole run
  bool stream_tape = false;  // the run streams its tape in chunks (outputs.streaming)

  YAML::Node resolved;  // every field, defaults included
};

// load_scenario() bounds every count it stores in an int to the int range, and the tape's memory
// before the run starts: a tape kept in memory holds every physics step, so
// (duration/dt + 1) × tape_bytes_per_step() must not exceed kMaxTapeBytes; a streamed one holds
// one chunk.
inline constexpr size_t kMaxTapeBytes = size_t{8} << 30;  // 8 GiB
// Above this a run's tape streams to disk in chunks (outputs.streaming: auto): plots and video,
// which need the whole tape, are then refused with the reason.
inline constexpr size_t kStreamAboveTapeBytes = size_t{512} << 20;  // 512 MiB
// The most physics steps a run may take, streamed or not (24 h at 1 ms is 8.64e7).
inline constexpr long long kMaxRunSteps = 1'000'000'000;
// Bytes one physics step takes in the tape (cartpole/core/tape.h).
size_t tape_bytes_per_step(size_t disturbance_columns, size_t controller_channels);

// The Scenario part of compile_scenario(path, overrides), for code that edits one before running
// it (compile_scenario(Scenario) compiles the edited copy). `overrides` are "dotted.key=value"
// strings from --set, applied before validation (value parsed as YAML). Throws cartpole::Error
// naming the file, the key, what was expected and what was found.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Every file a run of `scenario` reads, as absolute paths in a fixed order: the scenario file, its
// model, a nominal URDF, the controller's own (a plugin library). Meshes are not among them: only
// the video reads them, never the physics.
std::vector<std::string> scenario_input_files(const Scenario& scenario);

}  // namespace cartpole
