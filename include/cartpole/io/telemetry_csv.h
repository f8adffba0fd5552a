// telemetry.csv: one row per (decimated) tape row. The header names every column with its unit,
// e.g. "theta [rad]". Numbers are written in the shortest form that reads back to the same
// double, so the same run gives byte-identical files.
#pragma once

#include <string>

#include "cartpole/core/tape.h"

namespace cartpole {

std::string telemetry_csv(const Tape& tape, int decimation);

// Reads a telemetry.csv back into a tape (disturbance schedules are not in the file: they come
// from the run's scenario.yaml). Throws cartpole::Error naming the file, line and column on a
// malformed file.
Tape read_telemetry_csv(const std::string& path);

}  // namespace cartpole
