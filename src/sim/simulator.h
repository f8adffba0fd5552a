// The simulator owns the clock: a fixed physics step dt, a control period that is an integer
// multiple of it, zero-order hold on the command, actuation and disturbances re-applied every
// physics step (docs/data-flow.md). It sees the plant's true state; the controller
// sees only what the sensors make of it. Everything that changes during a run is a RunState,
// which can be captured at any step and a run continued from (run_from), bit for bit.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/core/error.h"
#include "cartpole/core/tape.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/actuator.h"
#include "src/sim/disturbances.h"
#include "cartpole/sim/run_state.h"
#include "cartpole/sim/sensors.h"

namespace cartpole {

struct SimulationConfig {
  double duration = 20.0;          // s
  int control_steps = 1;           // physics steps per control period
  double fall_angle = 1.5;         // rad; |theta| beyond this ends the run as `fell`
  double track_lower = -std::numeric_limits<double>::infinity();  // m, finite track ends
  double track_upper = std::numeric_limits<double>::infinity();
  double track_margin = 5e-3;      // m; within this of a track end counts as `track_limit`
  // 0: the tape keeps every row. n > 0: the run streams: every n rows, and at the end, the rows
  // recorded since the last hand-over go to `on_rows` (run()) and leave the tape, so memory holds
  // at most n rows whatever the duration; RunResult::tape then holds the last chunk only.
  size_t chunk_rows = 0;
};

// A RunState that does not fit the run it is to continue (Simulator::run_from): its message says
// what differs, without the state's file, which the caller names.
class RunStateMismatch : public Error {
 public:
  using Error::Error;
};

class Simulator {
 public:
  Simulator(Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
            const Disturbances& disturbances, const SimulationConfig& config);

  // Runs from `initial`. `interrupt` (may be null) is polled each step; `progress` (may be
  // empty) is called about every 1 % of sim time with the fraction done.
  // With config.chunk_rows > 0, `on_rows` receives each chunk (every row exactly once, in order).
  RunResult run(const JointState& initial, const std::atomic<bool>* interrupt = nullptr,
                const std::function<void(double)>& progress = {},
                const std::function<void(const Tape&)>& on_rows = {});

  // Continues a run from a captured state: the tape starts at the state's step, and every row is
  // bit-identical to the uninterrupted run's on the same parts. The parts may be configured
  // differently (a fork with other gains, noise or forces) where the state still fits; throws
  // RunStateMismatch naming what does not: another physics step, a step past the run's end,
  // another controller type or channel count, another number of disturbances, a delay line the
  // saved one is too short for, or a part that cannot restore.
  RunResult run_from(const RunState& state, const std::atomic<bool>* interrupt = nullptr,
                     const std::function<void(double)>& progress = {},
                     const std::function<void(const Tape&)>& on_rows = {});

  // Captures states in every later run and run_from. Throws cartpole::Error now if the plant or
  // the controller cannot snapshot.
  void capture_states(StateCapture capture);

 private:
  // Drives a RunLoop (src/sim/run_loop.h) from `state` to the end with the controller.
  RunResult loop(RunState state, const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                 const std::function<void(const Tape&)>& on_rows);

  Plant& plant_;
  Sensors& sensors_;
  Controller& controller_;
  Actuator& actuator_;
  const Disturbances& disturbances_;
  SimulationConfig config_;
  StateCapture capture_;
};

}  // namespace cartpole
