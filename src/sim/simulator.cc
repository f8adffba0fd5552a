#include "src/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/sim/run_loop.h"

namespace cartpole {

Simulator::Simulator(Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
                     const Disturbances& disturbances, const SimulationConfig& config)
    : plant_(plant),
      sensors_(sensors),
      controller_(controller),
      actuator_(actuator),
      disturbances_(disturbances),
      config_(config) {}

RunResult Simulator::run(const JointState& initial, const std::atomic<bool>* interrupt,
                         const std::function<void(double)>& progress,
                         const std::function<void(const Tape&)>& on_rows) {
  // Every stateful part starts from its initial state, so two runs on the same objects give the
  // same tape (the plant's state is set from `initial`).
  controller_.reset();
  sensors_.reset();
  actuator_.reset();
  plant_.set_state(initial);
  RunState state;
  state.dt = plant_.dt();
  state.control_steps = config_.control_steps;
  state.channels.assign(controller_.channel_names().size(), 0.0);
  state.disturbance_values.assign(disturbances_.column_names().size(), 0.0);
  return loop(std::move(state), interrupt, progress, on_rows);
}

RunResult Simulator::run_from(const RunState& state, const std::atomic<bool>* interrupt,
                              const std::function<void(double)>& progress,
                              const std::function<void(const Tape&)>& on_rows) {
  const double dt = plant_.dt();
  const long long total_steps = std::llround(config_.duration / dt);
  auto refuse = [](const std::string& what) { throw RunStateMismatch("cannot continue from this state: " + what); };
  if (state.dt != dt) {
    refuse("it was taken at a physics step of " + format_double(state.dt) + " s, this run steps " +
           format_double(dt) + " s");
  }
  if (state.step < 0 || state.step > total_steps) {
    refuse("it is at t = " + format_double(state.time()) + " s (step " + std::to_string(state.step) +
           "), outside this run of " + format_double(config_.duration) + " s");
  }
  if (state.channels.size() != controller_.channel_names().size()) {
    refuse("its controller had " + std::to_string(state.channels.size()) + " telemetry channels, this one has " +
           std::to_string(controller_.channel_names().size()));
  }
  if (state.disturbance_values.size() != disturbances_.column_names().size()) {
    refuse("it had " + std::to_string(state.disturbance_values.size()) + " disturbances, this run has " +
           std::to_string(disturbances_.column_names().size()));
  }
  // Before step k observes, an uninterrupted run's delay line holds min(k, delay + 1) states.
  const auto needed = static_cast<size_t>(std::min<long long>(state.step, sensors_.delay_line_steps() + 1LL));
  if (state.sensors.history.size() < needed) {
    refuse("its sensor delay line holds " + std::to_string(state.sensors.history.size()) +
           " past states, this run's sensor delay needs " + std::to_string(needed));
  }
  controller_.reset();
  sensors_.reset();
  actuator_.reset();
  try {
    plant_.restore(state.plant);
    sensors_.restore(state.sensors);
    actuator_.restore(state.actuator);
    controller_.restore(state.controller);
  } catch (const Error& error) {
    refuse(error.what());
  }
  RunState continued = state;
  continued.control_steps = config_.control_steps;
  return loop(std::move(continued), interrupt, progress, on_rows);
}

void Simulator::capture_states(StateCapture capture) {
  if (!capture.steps.empty()) {
    if (!plant_.can_snapshot()) throw Error("the '" + plant_.name() + "' engine cannot save a run's state");
    if (!controller_.snapshot()) {
      throw Error("controller '" + controller_.type() + "' cannot save its state (it keeps no snapshot)");
    }
  }
  std::sort(capture.steps.begin(), capture.steps.end());
  capture_ = std::move(capture);
}

RunResult Simulator::loop(RunState state, const std::atomic<bool>* interrupt,
                          const std::function<void(double)>& progress,
                          const std::function<void(const Tape&)>& on_rows) {
  RunLoop loop(plant_, sensors_, controller_, actuator_, disturbances_, config_, capture_, std::move(state), interrupt,
               progress, on_rows);
  while (loop.advance()) {
    try {
      const double command = controller_.update(loop.sensed());
      loop.answer(command);
    } catch (const ControllerFault& fault) {
      loop.fail(RunStatus::diverged, fault.what());
    } catch (const ControllerError& failure) {
      loop.fail(RunStatus::error, failure.what());
    }
  }
  // Moved, not copied: every caller returns it straight away, and a copy of the whole tape at
  // the end of each run cost its allocation and a page fault per 4 KiB of it.
  return loop.take_result();
}

}  // namespace cartpole
