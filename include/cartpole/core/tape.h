// The tape: the time series of a run, one row per physics step, from which telemetry, metrics,
// plots and video are made. Row k holds the state at t_k and the inputs held over [t_k, t_k+dt);
// the final row holds the state at the end time (inputs repeated from the row before). A run's
// result (RunResult: how it ended, and its tape) is here too.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cartpole/core/signals.h"
#include "cartpole/core/schedule.h"

namespace cartpole {

// The joints' own forces at a state (the plant's damping and Coulomb friction), generalized
// forces on x (N) and θ (N·m). External inputs are not in here: they are force_applied and the
// disturbance columns.
struct JointLoads {
  double cart_damping = 0.0;
  double cart_friction = 0.0;
  double pole_damping = 0.0;
  double pole_friction = 0.0;
  bool cart_stuck = false;
  bool pole_stuck = false;
};

struct Tape {
  std::vector<double> t;                 // s
  std::vector<JointState> true_state;
  std::vector<SensedState> sensed;       // the last sample the controller was given (held)
  std::vector<double> force_command;     // N, the controller's output (held between updates)
  std::vector<double> force_applied;     // N, after the actuator's limits
  std::vector<unsigned char> actuator_limiting;  // 1 when saturation or rate limit acted
  std::vector<JointLoads> joint_loads;           // at the row's state

  std::vector<std::string> disturbance_columns;  // names with units
  std::vector<Schedule> disturbance_schedules;   // for per-window metrics
  std::vector<double> disturbance_values;        // row-major: rows × disturbance_columns.size()

  std::vector<std::string> controller_channels;  // names
  std::vector<double> controller_values;         // row-major: rows × controller_channels.size()

  size_t rows() const { return t.size(); }
  double disturbance(size_t row, size_t column) const {
    return disturbance_values[row * disturbance_columns.size() + column];
  }
  double controller(size_t row, size_t column) const {
    return controller_values[row * controller_channels.size() + column];
  }
  // Index of a controller channel by name, or -1.
  int controller_channel(const std::string& name) const;
};


// How a run ended and what it recorded.
// error: the controller's own code failed (a Python controller raised an exception); the message
// names the controller, the time and the traceback.
enum class RunStatus { completed, fell, diverged, track_limit, interrupted, error };
std::string to_string(RunStatus status);
// Every status's name, in the enum's order: what metrics.json, goldens and campaigns may name.
const std::vector<std::string>& run_status_names();

struct RunResult {
  RunStatus status = RunStatus::completed;
  double t_end = 0.0;     // s
  std::string message;    // why the run ended early
  Tape tape;
};

}  // namespace cartpole
