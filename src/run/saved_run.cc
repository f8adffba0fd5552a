#include "src/run/saved_run.h"

#include <filesystem>
#include <fstream>

#include "cartpole/core/error.h"
#include "src/io/run_model_files.h"
#include "src/io/telemetry_csv.h"
#include "cartpole/model/urdf_loader.h"
#include "src/sim/disturbances.h"
#include "src/run/run_directory.h"

namespace cartpole {
namespace {

// The tape is read back, never re-simulated, so the controller need not be one this process can
// build. A run of a caller's controller object (run_scenario(scenario, controller); a Python object
// given to cartpole.run) records only its type and rate, which may name no registered type (or
// type python without the module and class that would make one); write_run_outputs marks such a
// scenario.yaml in its header comment, and it is loaded with the zero-force controller in its
// place. The header is searched as text: nothing of the file is parsed before load_scenario.
std::vector<std::string> controller_stand_in(const std::filesystem::path& scenario_file) {
  std::ifstream in(scenario_file, std::ios::binary);
  std::string header(512, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<size_t>(in.gcount()));
  const bool object_controller = header.find(std::string("\n") + kObjectControllerNote) != std::string::npos;
  return object_controller ? std::vector<std::string>{"controller.type=none"} : std::vector<std::string>{};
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
