#include "cartpole/scenario/run_layout.h"

#include <cmath>
#include <limits>

#include "src/scenario/scenario.h"

namespace cartpole {

Tape RunLayout::empty_tape() const {
  Tape tape;
  tape.disturbance_columns = disturbance_columns;
  tape.disturbance_schedules = disturbance_schedules;
  tape.controller_channels = controller_channels;
  return tape;
}

RunLayout run_layout(const Scenario& scenario) {
  RunLayout layout;
  const double steps = std::round(scenario.duration / scenario.dt);
  // A compiled scenario has at most kMaxRunSteps; one built in code is only kept from wrapping.
  layout.steps = steps < 9e18 ? static_cast<long long>(steps) : std::numeric_limits<long long>::max();
  layout.control_steps = scenario.control_steps;
  for (const DisturbanceSpec& spec : scenario.disturbances) {
    layout.disturbance_labels.push_back(spec.label);
    layout.disturbance_columns.push_back(disturbance_column_name(spec.label, spec.unit));
    layout.disturbance_schedules.push_back(spec.schedule);
  }
  // The one controller made at compile time: its channels are the tape's ctrl_* columns.
  layout.controller_channels = scenario.controller->make()->channel_names();
  layout.bytes_per_step = tape_bytes_per_step(layout.disturbance_columns.size(), layout.controller_channels.size());
  // Rows: every step's start state plus the end state.
  layout.tape_bytes = (steps + 1.0) * static_cast<double>(layout.bytes_per_step);
  layout.stream_tape = scenario.outputs.streaming == "always" ||
                       (scenario.outputs.streaming == "auto" && layout.tape_bytes > static_cast<double>(kStreamAboveTapeBytes));
  return layout;
}

}  // namespace cartpole
