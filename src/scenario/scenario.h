// A scenario: everything a run needs, as data (architecture.md, example 1). load_scenario() reads
// and validates a YAML file (with --set overrides) and resolves every field, defaults included;
// `resolved` is the YAML written beside a run's outputs so the run can be reproduced exactly.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "src/core/signals.h"
#include "src/sim/actuator.h"
#include "src/sim/disturbances.h"
#include "src/sim/sensors.h"

namespace cartpole {

enum class PlantEngine { bullet, analytic };
enum class Integrator { semi_implicit, rk4 };

// A controller parameter as written in the scenario, passed to the controller's field table.
struct ControllerParameter {
  std::string name;   // key under controller:, e.g. "robust_term"
  std::string text;   // the scalar as written (sequences are joined, e.g. centres "a, b; c, d")
  std::string where;  // "file:line: controller.name" for messages
};

// A disturbance entry before it is resolved against a model (link names to indices).
struct DisturbanceSpec {
  Disturbance disturbance;  // link left -1; link_name holds the name
  std::string link_name;
  std::string where;
};

struct MetricSettings {
  double settling_band = 0.01;  // rad, absolute band of settling_time and recovery times
};

// Video of a run (render/): frames sampled in sim time at `fps`, encoded in-process.
struct VideoSettings {
  bool enabled = false;          // also turned on by `cartpole run --video`
  std::string format = "mp4";    // mp4 (H.264, yuv420p) | png (a numbered frame sequence)
  double fps = 30.0;
  int width = 640;               // pixels
  int height = 480;
  std::string camera = "follow"; // follow (tracks the cart) | fixed
  double fov_deg = 45.0;         // vertical field of view
  double distance = 3.0;         // m from the camera to its target
  int crf = 23;                  // x264 constant rate factor (0-51)
  std::string preset = "veryfast";  // x264 preset
};

struct OutputSettings {
  int telemetry_decimation = 1;  // write every n-th tape row to telemetry.csv
  VideoSettings video;
};

struct Scenario {
  std::string file;  // the scenario file as given
  std::string name;
  std::string description;
  std::string model_path;  // resolved: relative to the scenario file's directory
  std::string cart_joint;  // empty: found by structure
  std::string pole_joint;

  PlantEngine engine = PlantEngine::bullet;
  Integrator integrator = Integrator::rk4;
  double dt = 1e-3;          // s, physics step
  double gravity = 9.8;      // m/s², along −z of the world
  JointState initial_state;
  double duration = 20.0;    // s
  std::uint64_t seed = 0;

  std::string controller_type;  // pct_rbfn | lqr | pd | none
  double control_rate_hz = 1000.0;
  int control_steps = 1;        // physics steps per control period (1/(rate·dt), checked integral)
  std::vector<ControllerParameter> controller_parameters;

  SensorsConfig sensors;
  ActuatorConfig actuator;
  std::vector<DisturbanceSpec> disturbances;
  double fall_angle = 1.5;      // rad
  double track_margin = 5e-3;   // m
  MetricSettings metrics;
  OutputSettings outputs;

  YAML::Node resolved;  // every field, defaults included (controller fields added by the factory)
};

// Reads and validates a scenario. `overrides` are "dotted.key=value" strings from --set, applied
// before validation (value parsed as YAML). Throws cartpole::Error naming the file, the key, what
// was expected and what was found.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

const std::vector<std::string>& controller_types();

}  // namespace cartpole
