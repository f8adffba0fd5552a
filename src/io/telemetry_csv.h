// telemetry.csv: one row per (decimated) tape row. The header names every column with its unit,
// e.g. "theta [rad]". Numbers are written in the shortest form that reads back to the same
// double, so the same run gives byte-identical files.
#pragma once

#include <string>

#include "src/sim/tape.h"

namespace cartpole {

std::string telemetry_csv(const Tape& tape, int decimation);

}  // namespace cartpole
