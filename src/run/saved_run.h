// A run directory read back, for whatever re-uses a run without re-simulating it (`cartpole
// render`, `cartpole plot`): the resolved scenario, the run's own copy of the model (checked
// against the digests in run.json), the tape from telemetry.csv with the disturbance schedules
// restored, and what the renderer draws for each disturbance.
#pragma once

#include <string>
#include <vector>

#include "cartpole/core/disturbance_drawing.h"
#include "cartpole/core/tape.h"
#include "cartpole/model/model_description.h"
#include "src/scenario/scenario.h"

namespace cartpole {

struct SavedRun {
  Scenario scenario;
  ModelDescription model;
  Tape tape;
  std::vector<DisturbanceDrawing> disturbance_drawings;
};

// Throws cartpole::Error naming the directory and the file that is missing, changed or malformed.
SavedRun load_saved_run(const std::string& run_directory);

}  // namespace cartpole
