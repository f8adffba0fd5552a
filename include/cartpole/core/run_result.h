// How a run ended and what it recorded: plain data read by metrics, I/O, plots and the renderer.
#pragma once

#include <string>
#include <vector>

#include "cartpole/core/tape.h"

namespace cartpole {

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
