// A cartpole run directory as an experiment: its telemetry.csv's sensed x and θ (and sensed
// velocities) and the controller's commanded force, at the run's control updates, so that a
// simulated rig goes through the same fit as a real one. The run's scenario gives the physics step,
// the control period and gravity; its model is not used (the identifier is told only --model).
#pragma once

#include <string>

#include "src/identify/experiment_log.h"

namespace cartpole::identify {

// Throws cartpole::Error naming the directory or file: not a run directory, files changed since
// the run (load_saved_run()), a telemetry decimation that does not divide the control period
// (the force between two written rows would be unknown). Not yet validated (validate_log()).
ExperimentLog read_run_directory_log(const std::string& run_directory);

}  // namespace cartpole::identify
