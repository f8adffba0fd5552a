// How a run ended and what it recorded: plain data read by metrics, I/O, plots and the renderer.
#pragma once

#include <string>

#include "cartpole/core/tape.h"

namespace cartpole {

enum class RunStatus { completed, fell, diverged, track_limit, interrupted };
std::string to_string(RunStatus status);

struct RunResult {
  RunStatus status = RunStatus::completed;
  double t_end = 0.0;     // s
  std::string message;    // why the run ended early
  Tape tape;
};

}  // namespace cartpole
