// Everything that changes during a run, in one value (MuJoCo's mjData beside its mjModel): the
// plant's and the engine's state, the sensors' delay lines, held samples and generator states, the
// actuator's applied force, the controller's internal state, the held command and the step
// counter. Each part's snapshot type is declared beside the part. Disturbances are pure functions
// of time once bound and carry no state. A run restored from a RunState taken at step k continues
// bit-identical to the run it was taken from (Simulator::run_from).
#pragma once

#include <functional>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/core/signals.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/sensors.h"

namespace cartpole {

struct RunState {
  long long step = 0;     // k: the state at the start of physics step k, t = k·dt
  double dt = 0.0;        // s, the physics step it was taken at
  int control_steps = 1;  // physics steps per control period
  double command = 0.0;   // N, the held controller command
  SensedState sensed;     // what the controller was last given
  std::vector<double> channels;  // the controller's channel values after its last update
  std::vector<double> disturbance_values;  // each disturbance's magnitude over the last step
  PlantSnapshot plant;
  SensorsSnapshot sensors;
  ActuatorSnapshot actuator;
  ControllerSnapshot controller;

  double time() const { return static_cast<double>(step) * dt; }
};

// States to capture during a run: at the start of each of `steps` (physics step indices, t = k·dt)
// that the run reaches, `on_state` receives the whole RunState.
struct StateCapture {
  std::vector<long long> steps;
  std::function<void(const RunState&)> on_state;
};

}  // namespace cartpole
