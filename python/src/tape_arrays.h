// A run's tape as numpy arrays, one per telemetry.csv column (names without the unit: "t", "x",
// "sensed_theta", "force_applied", "dist_phi", "ctrl_force", ...). Each array is a read-only view
// of the tape's own storage (strided where the tape keeps rows of structs), kept alive by the
// run it belongs to: no copy of the tape, let alone one per step.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "cartpole/core/tape.h"

namespace cartpole {

// `owner` keeps `tape` alive for as long as any array exists.
pybind11::dict tape_arrays(const Tape& tape, const std::shared_ptr<const void>& owner);

}  // namespace cartpole
