#include "src/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"

namespace cartpole {

Simulator::Simulator(Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
                     const Disturbances& disturbances, const SimulationConfig& config)
    : plant_(plant),
      sensors_(sensors),
      controller_(controller),
      actuator_(actuator),
      disturbances_(disturbances),
      config_(config) {}

namespace {

std::string velocity_clamp_message(const JointState& s, double limit) {
  std::ostringstream text;
  text << (std::abs(s.x_dot) >= limit ? "the cart velocity" : "the pole angular velocity")
       << " reached the engine's velocity clamp (" << limit << "): the motion is no longer the model's";
  return text.str();
}

bool finite(const JointState& s) {
  return std::isfinite(s.x) && std::isfinite(s.x_dot) && std::isfinite(s.theta) && std::isfinite(s.theta_dot);
}

bool finite(const SensedState& s) {
  return std::isfinite(s.x) && std::isfinite(s.x_dot) && std::isfinite(s.theta) && std::isfinite(s.theta_dot);
}

std::string non_finite_sensed_message(const SensedState& s) {
  std::ostringstream text;
  text << "the sensed state became non-finite (";
  const std::pair<const char*, double> channels[] = {{"x", s.x}, {"x_dot", s.x_dot}, {"theta", s.theta},
                                                     {"theta_dot", s.theta_dot}};
  const char* separator = "";
  for (const auto& [name, value] : channels) {
    if (std::isfinite(value)) continue;
    text << separator << "sensors." << name << " reads " << value;
    separator = ", ";
  }
  text << "): no controller can act on it";
  return text.str();
}

}  // namespace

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

RunState Simulator::captured(const RunState& state) const {
  RunState s = state;
  s.plant = plant_.snapshot();
  s.sensors = sensors_.snapshot();
  s.actuator = actuator_.snapshot();
  s.controller = *controller_.snapshot();
  return s;
}

RunResult Simulator::loop(RunState s, const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                          const std::function<void(const Tape&)>& on_rows) {
  RunResult result;
  Tape& tape = result.tape;
  const double dt = plant_.dt();
  const double velocity_limit = plant_.velocity_limit();
  // Steps are counted, never accumulated, so t_k = k·dt exactly and the end time is exact.
  const long long total_steps = std::llround(config_.duration / dt);
  tape.disturbance_columns = disturbances_.column_names();
  tape.disturbance_schedules = disturbances_.schedules();
  tape.controller_channels = controller_.channel_names();
  const bool streaming = config_.chunk_rows > 0;
  const size_t reserve = streaming ? config_.chunk_rows : static_cast<size_t>(total_steps - s.step + 1);
  tape.t.reserve(reserve);
  tape.true_state.reserve(reserve);
  tape.sensed.reserve(reserve);
  tape.force_command.reserve(reserve);
  tape.force_applied.reserve(reserve);
  tape.actuator_limiting.reserve(reserve);
  tape.joint_loads.reserve(reserve);
  tape.disturbance_values.reserve(reserve * tape.disturbance_columns.size());
  tape.controller_values.reserve(reserve * tape.controller_channels.size());

  // The held command, the last sensed state, channel and disturbance values live in `s`.
  double& command = s.command;
  SensedState& sensed = s.sensed;
  std::vector<double>& channels = s.channels;
  std::vector<double>& magnitudes = s.disturbance_values;
  PlantInput input;
  long long next_progress = s.step;
  auto next_capture = std::lower_bound(capture_.steps.begin(), capture_.steps.end(), s.step);

  auto record = [&](double t, const JointState& state, double applied) {
    tape.t.push_back(t);
    tape.true_state.push_back(state);
    tape.sensed.push_back(sensed);
    tape.force_command.push_back(command);
    tape.force_applied.push_back(applied);
    tape.actuator_limiting.push_back(actuator_.limiting() ? 1 : 0);
    const JointDynamicsForces joint = plant_.joint_dynamics_forces();
    tape.joint_loads.push_back(JointLoads{joint.damping[0], joint.friction[0], joint.damping[1],
                                          joint.friction[1], joint.stuck[0], joint.stuck[1]});
    tape.disturbance_values.insert(tape.disturbance_values.end(), magnitudes.begin(), magnitudes.end());
    tape.controller_values.insert(tape.controller_values.end(), channels.begin(), channels.end());
  };
  // Streaming: hand the rows over and start the next chunk (capacity kept: no reallocation).
  auto hand_over = [&]() {
    if (on_rows) on_rows(tape);
    tape.t.clear();
    tape.true_state.clear();
    tape.sensed.clear();
    tape.force_command.clear();
    tape.force_applied.clear();
    tape.actuator_limiting.clear();
    tape.joint_loads.clear();
    tape.disturbance_values.clear();
    tape.controller_values.clear();
  };
  auto end = [&](RunStatus status, double t, std::string message) {
    if (streaming && on_rows) on_rows(tape);  // the last chunk, which the tape keeps
    result.status = status;
    result.t_end = t;
    result.message = std::move(message);
    // Moved, not copied: every caller returns it straight away, and a copy of the whole tape at
    // the end of each run cost its allocation and a page fault per 4 KiB of it.
    return std::move(result);
  };

  for (long long& k = s.step;; ++k) {
    while (next_capture != capture_.steps.end() && *next_capture == k) {
      capture_.on_state(captured(s));
      ++next_capture;
    }
    const double t = static_cast<double>(k) * dt;
    const JointState state = plant_.state();
    if (!finite(state)) {
      record(t, state, actuator_.applied());
      return end(RunStatus::diverged, t, "the plant state became non-finite");
    }
    // At the engine's velocity clamp the engine no longer integrates the model's equations: report
    // it, never a "completed" run of clamped motion (a non-physical model, a runaway force).
    if (std::abs(state.x_dot) >= velocity_limit || std::abs(state.theta_dot) >= velocity_limit) {
      record(t, state, actuator_.applied());
      return end(RunStatus::diverged, t, velocity_clamp_message(state, velocity_limit));
    }
    sensors_.observe(t, state);
    if (k == total_steps) {
      record(t, state, actuator_.applied());
      return end(RunStatus::completed, t, "");
    }
    if (std::abs(state.theta) > config_.fall_angle) {
      record(t, state, actuator_.applied());
      return end(RunStatus::fell, t, "|theta| exceeded the fall angle");
    }
    if (state.x <= config_.track_lower + config_.track_margin ||
        state.x >= config_.track_upper - config_.track_margin) {
      record(t, state, actuator_.applied());
      return end(RunStatus::track_limit, t, "the cart reached the end of its track");
    }
    if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) {
      record(t, state, actuator_.applied());
      return end(RunStatus::interrupted, t, "interrupted");
    }

    if (k % config_.control_steps == 0) {
      sensed = sensors_.read();
      // As for a non-finite force (ControllerFault): the run ends `diverged`, saying which channel,
      // before any controller sees the value.
      if (!finite(sensed)) {
        record(t, state, actuator_.applied());
        return end(RunStatus::diverged, t, non_finite_sensed_message(sensed));
      }
      try {
        command = controller_.update(sensed);
      } catch (const ControllerFault& fault) {
        record(t, state, actuator_.applied());
        return end(RunStatus::diverged, t, fault.what());
      } catch (const ControllerError& failure) {
        record(t, state, actuator_.applied());
        return end(RunStatus::error, t, failure.what());
      }
      channels = controller_.channel_values();
    }
    input.cart_force = actuator_.apply(command, dt);
    input.pole_joint_torque = 0.0;
    input.point_forces.clear();
    input.link_torques.clear();
    disturbances_.apply(t, dt, input, magnitudes);
    record(t, state, input.cart_force);
    if (streaming && tape.rows() >= config_.chunk_rows) hand_over();
    plant_.step(input);

    if (progress && k >= next_progress) {
      progress(static_cast<double>(k) / static_cast<double>(total_steps));
      next_progress += std::max<long long>(1, total_steps / 100);
    }
  }
}

}  // namespace cartpole
