// The shape of a run of a compiled scenario, computed once when it is compiled: how many physics
// steps, the tape's columns (disturbances, controller channels) and their schedules on whole
// steps, and the tape's size, in memory or streamed. The run, the streamed telemetry writer and
// the metrics read it instead of building throwaway controllers and disturbances to learn it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cartpole/core/schedule.h"
#include "cartpole/core/tape.h"

namespace cartpole {

struct Scenario;

struct RunLayout {
  long long steps = 0;     // physics steps: duration / dt, a whole number (checked at compile)
  int control_steps = 1;   // physics steps per control period
  std::vector<std::string> disturbance_labels;   // as the scenario names them
  std::vector<std::string> disturbance_columns;  // telemetry column names, with units
  std::vector<Schedule> disturbance_schedules;   // on whole steps of dt
  std::vector<std::string> controller_channels;  // of the scenario's own controller
  size_t bytes_per_step = 0;  // tape memory per row
  double tape_bytes = 0.0;    // (steps + 1) rows
  bool stream_tape = false;   // the run streams its tape in chunks (outputs.streaming)

  // A tape with these columns and no rows (the telemetry writer's and the metrics' header).
  Tape empty_tape() const;
};

// The layout of `scenario` (its model must be loaded): builds its disturbances and one controller
// of its recipe to read their columns. Decides streaming from outputs.streaming and the size.
RunLayout run_layout(const Scenario& scenario);

}  // namespace cartpole
