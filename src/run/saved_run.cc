#include "cartpole/run/saved_run.h"

#include <filesystem>

#include "cartpole/controllers/controller_registry.h"
#include "cartpole/core/error.h"
#include "cartpole/io/run_model_files.h"
#include "cartpole/io/telemetry_csv.h"
#include "cartpole/model/urdf_loader.h"
#include "cartpole/sim/disturbances.h"

namespace cartpole {
namespace {

// The tape is read back, never re-simulated, so the controller need not be one this process can
// build: a run of a caller's controller object (run_scenario(scenario, controller); a Python
// object given to cartpole.run) records only its type and rate, which may name no registered type
// (or type python without the module and class that would make one). Such a scenario is loaded
// with the zero-force controller in its place.
std::vector<std::string> controller_stand_in(const std::filesystem::path& scenario_file) {
  YAML::Node controller;
  try {
    controller = YAML::LoadFile(scenario_file.string())["controller"];
  } catch (const YAML::Exception&) {
    return {};  // load_scenario says what is wrong with the file
  }
  if (!controller.IsMap() || !controller["type"] || !controller["type"].IsScalar()) return {};
  const std::string type = controller["type"].Scalar();
  const bool built_elsewhere = controller.size() == 2 && controller["rate_hz"] &&
                               (controller_registry().find(type) == nullptr || type == "python");
  if (!built_elsewhere) return {};
  return {"controller.type=none"};
}

}  // namespace

SavedRun load_saved_run(const std::string& run_directory) {
  namespace fs = std::filesystem;
  const fs::path dir(run_directory);
  if (!fs::is_directory(dir)) {
    throw Error(run_directory + (fs::exists(dir) ? ": not a directory (expected a run directory, the output of cartpole run --out)"
                                                 : ": no such run directory"));
  }
  for (const char* file : {"scenario.yaml", "telemetry.csv"}) {
    if (fs::exists(dir / file) && !fs::is_regular_file(dir / file)) {
      throw Error((dir / file).string() + ": not a regular file (expected the run's " + file + ")");
    }
    if (!fs::exists(dir / file)) {
      throw Error(run_directory + ": not a run directory (no " + file + "; expected the output of cartpole run --out)");
    }
  }
  verify_run_model_files(run_directory);  // never use a model other than the one that ran
  SavedRun saved{load_scenario((dir / "scenario.yaml").string(), controller_stand_in(dir / "scenario.yaml")), {}, {}, {}};
  const Scenario& s = saved.scenario;
  saved.model = s.model;  // the run's copy of the model, with the scenario's model_overrides
  saved.tape = read_telemetry_csv((dir / "telemetry.csv").string());
  const Disturbances disturbances(s.disturbances, saved.model, Eigen::Vector3d(0.0, 0.0, -s.gravity));
  if (saved.tape.disturbance_columns.size() != disturbances.size()) {
    throw Error(run_directory + ": scenario.yaml lists " + std::to_string(disturbances.size()) +
                " disturbances but telemetry.csv has " + std::to_string(saved.tape.disturbance_columns.size()) +
                " disturbance columns");
  }
  saved.tape.disturbance_schedules = disturbances.schedules();
  saved.disturbance_drawings = disturbances.drawings();
  return saved;
}

}  // namespace cartpole
