#include "src/identify/run_directory_log.h"

#include <cmath>
#include <filesystem>

#include "cartpole/core/error.h"
#include "src/run/saved_run.h"

namespace cartpole::identify {

ExperimentLog read_run_directory_log(const std::string& run_directory) {
  // The one use of the scenario API here: the run's own files, verified against run.json.
  const SavedRun run = load_saved_run(run_directory);
  const Scenario& scenario = run.scenario;
  const int decimation = scenario.outputs.telemetry_decimation;
  const int control_steps = scenario.control_steps;
  ExperimentLog log;
  log.source = run_directory;
  log.file = (std::filesystem::path(run_directory) / "telemetry.csv").string();
  if (control_steps % decimation != 0) {
    throw Error(log.file + ": written every " + std::to_string(decimation) + " physics steps, which does not divide the control period of " +
                std::to_string(control_steps) + " steps (outputs.telemetry_decimation): the commanded force between rows is unknown");
  }
  log.substeps = control_steps;
  log.gravity = scenario.gravity;
  const Tape& tape = run.tape;
  for (size_t r = 0; r < tape.rows(); ++r) {
    // The rows at control updates: there the sensed state is the sample the controller was given
    // and the command is the one it held over the next period. The run's last row (written
    // whatever the decimation) is off this grid unless it falls on an update.
    const long long step = std::llround(tape.t[r] / scenario.dt);
    if (step % control_steps != 0 || std::abs(tape.t[r] - static_cast<double>(step) * scenario.dt) > 1e-9 * scenario.dt + 1e-12) {
      continue;
    }
    log.t.push_back(tape.t[r]);
    log.force.push_back(tape.force_command[r]);
    log.x.push_back(tape.sensed[r].x);
    log.theta.push_back(tape.sensed[r].theta);
    log.x_dot.push_back(tape.sensed[r].x_dot);
    log.theta_dot.push_back(tape.sensed[r].theta_dot);
    log.line.push_back(r + 2);  // the header is line 1
  }
  // The final row repeats the inputs of the row before: its command was never held.
  return log;
}

}  // namespace cartpole::identify
