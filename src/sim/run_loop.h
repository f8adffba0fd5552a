// The simulator's loop over physics steps, as an object that pauses at each control update:
// Simulator::run and run_from drive it to the end, answering each pause with their controller's
// update; a stepped run (cartpole.Simulation, the Gymnasium-style environments) answers it with a
// force from outside and keeps the loop, and so the parts, live between steps. One loop, so a
// stepped run is the simulator's own run bit for bit, without a snapshot and restore per step.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cartpole/core/tape.h"
#include "src/sim/simulator.h"

namespace cartpole {

class RunLoop {
 public:
  // Continues from `state` (at the start of its step, before the sensors observe there) on parts
  // already set to it (Simulator::run, run_from). The references must outlive the loop.
  RunLoop(Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
          const Disturbances& disturbances, const SimulationConfig& config, const StateCapture& capture,
          RunState state, const std::atomic<bool>* interrupt = nullptr,
          const std::function<void(double)>& progress = {}, const std::function<void(const Tape&)>& on_rows = {});

  // A loop paused at a control update, from paused_state() of one (on parts restored to it).
  struct Paused {};
  RunLoop(Paused, Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
          const Disturbances& disturbances, const SimulationConfig& config, const StateCapture& capture,
          RunState paused);

  // Steps until a control update needs a command (true: sensed() is what the controller is given)
  // or the run ends (false: take_result()).
  bool advance();
  // The pending update's answer: the command [N] and the controller's channel values after it.
  void answer(double command, std::vector<double> channels);
  // The same with the loop's controller's channel values (Simulator's loop), written in place.
  void answer(double command);
  // The pending update failed: the run ends here with `status` (diverged for a ControllerFault,
  // error for a ControllerError) and `message`.
  void fail(RunStatus status, std::string message);

  bool ended() const { return ended_; }
  const SensedState& sensed() const { return s_.sensed; }
  long long step() const { return s_.step; }
  // The loop's own part of the run state (the held command, channel and disturbance values).
  const RunState& state() const { return s_; }
  // The result, once ended(); the tape holds what the loop recorded (the last chunk when streaming).
  RunResult take_result() { return std::move(result_); }
  const RunResult& result() const { return result_; }

  // At a pause: the whole state (every part's snapshot), for the Paused constructor. It is taken
  // after the sensors read at the paused step, so it is not a state for Simulator::run_from.
  RunState paused_state() const { return captured(); }

 private:
  RunState captured() const;
  void record(double applied);
  bool end(RunStatus status, std::string message);
  // The rest of a physics step after its control update (if any): actuation, disturbances, the
  // tape row, the plant's step.
  void finish_step();

  Plant& plant_;
  Sensors& sensors_;
  Controller& controller_;
  Actuator& actuator_;
  const Disturbances& disturbances_;
  const SimulationConfig& config_;
  const StateCapture& capture_;
  const std::atomic<bool>* interrupt_ = nullptr;
  std::function<void(double)> progress_;
  std::function<void(const Tape&)> on_rows_;

  RunState s_;
  RunResult result_;
  double dt_;
  double velocity_limit_;
  long long total_steps_;
  bool streaming_;
  PlantInput input_;
  long long next_progress_;
  // The next step (>= the one being taken) with a control update, a multiple of control_steps:
  // counted, since a 64-bit division per step (k % control_steps) was a visible part of the loop.
  long long next_update_;
  std::vector<long long>::const_iterator next_capture_;
  // The step being taken: its time and the plant's state at its start.
  double t_ = 0.0;
  JointState state_;
  bool awaiting_answer_ = false;
  bool ended_ = false;
};

}  // namespace cartpole
