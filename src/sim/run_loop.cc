#include "src/sim/run_loop.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "cartpole/core/error.h"

namespace cartpole {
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

// The first step >= `step` at which the controller updates (step % control_steps == 0).
long long first_update_from(long long step, int control_steps) {
  const long long remainder = step % control_steps;
  return remainder == 0 ? step : step + (control_steps - remainder);
}

}  // namespace

RunLoop::RunLoop(Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
                 const Disturbances& disturbances, const SimulationConfig& config, const StateCapture& capture,
                 RunState state, const std::atomic<bool>* interrupt, const std::function<void(double)>& progress,
                 const std::function<void(const Tape&)>& on_rows)
    : plant_(plant),
      sensors_(sensors),
      controller_(controller),
      actuator_(actuator),
      disturbances_(disturbances),
      config_(config),
      capture_(capture),
      interrupt_(interrupt),
      progress_(progress),
      on_rows_(on_rows),
      s_(std::move(state)),
      dt_(plant.dt()),
      velocity_limit_(plant.velocity_limit()),
      // Steps are counted, never accumulated, so t_k = k·dt exactly and the end time is exact.
      total_steps_(std::llround(config.duration / dt_)),
      streaming_(config.chunk_rows > 0),
      next_progress_(s_.step),
      next_update_(first_update_from(s_.step, config.control_steps)),
      next_capture_(std::lower_bound(capture.steps.begin(), capture.steps.end(), s_.step)) {
  Tape& tape = result_.tape;
  tape.disturbance_columns = disturbances_.column_names();
  tape.disturbance_schedules = disturbances_.schedules();
  tape.controller_channels = controller_.channel_names();
  const size_t reserve = streaming_ ? config_.chunk_rows : static_cast<size_t>(total_steps_ - s_.step + 1);
  tape.t.reserve(reserve);
  tape.true_state.reserve(reserve);
  tape.sensed.reserve(reserve);
  tape.force_command.reserve(reserve);
  tape.force_applied.reserve(reserve);
  tape.actuator_limiting.reserve(reserve);
  tape.joint_loads.reserve(reserve);
  tape.disturbance_values.reserve(reserve * tape.disturbance_columns.size());
  tape.controller_values.reserve(reserve * tape.controller_channels.size());
}

RunLoop::RunLoop(Paused, Plant& plant, Sensors& sensors, Controller& controller, Actuator& actuator,
                 const Disturbances& disturbances, const SimulationConfig& config, const StateCapture& capture,
                 RunState paused)
    : RunLoop(plant, sensors, controller, actuator, disturbances, config, capture, std::move(paused)) {
  // The pause's step was captured (if asked) before it paused.
  while (next_capture_ != capture_.steps.end() && *next_capture_ == s_.step) ++next_capture_;
  t_ = static_cast<double>(s_.step) * dt_;
  state_ = plant_.state();
  next_update_ = first_update_from(s_.step + 1, config_.control_steps);
  awaiting_answer_ = true;
}

RunState RunLoop::captured() const {
  RunState s = s_;
  s.plant = plant_.snapshot();
  s.sensors = sensors_.snapshot();
  s.actuator = actuator_.snapshot();
  std::optional<ControllerSnapshot> controller = controller_.snapshot();
  // Simulator::capture_states refuses such a controller up front; paused_state() says it here.
  if (!controller) throw Error("controller '" + controller_.type() + "' cannot save its state (it keeps no snapshot)");
  s.controller = std::move(*controller);
  return s;
}

void RunLoop::record(double applied) {
  Tape& tape = result_.tape;
  tape.t.push_back(t_);
  tape.true_state.push_back(state_);
  tape.sensed.push_back(s_.sensed);
  tape.force_command.push_back(s_.command);
  tape.force_applied.push_back(applied);
  tape.actuator_limiting.push_back(actuator_.limiting() ? 1 : 0);
  const JointDynamicsForces joint = plant_.joint_dynamics_forces();
  tape.joint_loads.push_back(JointLoads{joint.damping[0], joint.friction[0], joint.damping[1], joint.friction[1],
                                        joint.stuck[0], joint.stuck[1]});
  tape.disturbance_values.insert(tape.disturbance_values.end(), s_.disturbance_values.begin(),
                                 s_.disturbance_values.end());
  tape.controller_values.insert(tape.controller_values.end(), s_.channels.begin(), s_.channels.end());
}

bool RunLoop::end(RunStatus status, std::string message) {
  record(actuator_.applied());
  if (streaming_ && on_rows_) on_rows_(result_.tape);  // the last chunk, which the tape keeps
  result_.status = status;
  result_.t_end = t_;
  result_.message = std::move(message);
  ended_ = true;
  awaiting_answer_ = false;
  return false;
}

void RunLoop::answer(double command, std::vector<double> channels) {
  s_.command = command;
  s_.channels = std::move(channels);
}

void RunLoop::answer(double command) {
  s_.command = command;
  controller_.write_channel_values(s_.channels);
}

void RunLoop::fail(RunStatus status, std::string message) { end(status, std::move(message)); }

void RunLoop::finish_step() {
  input_.cart_force = actuator_.apply(s_.command, dt_);
  input_.pole_joint_torque = 0.0;
  input_.point_forces.clear();
  input_.link_torques.clear();
  disturbances_.apply(t_, dt_, input_, s_.disturbance_values);
  record(input_.cart_force);
  Tape& tape = result_.tape;
  // Streaming: hand the rows over and start the next chunk (capacity kept: no reallocation).
  if (streaming_ && tape.rows() >= config_.chunk_rows) {
    if (on_rows_) on_rows_(tape);
    tape.t.clear();
    tape.true_state.clear();
    tape.sensed.clear();
    tape.force_command.clear();
    tape.force_applied.clear();
    tape.actuator_limiting.clear();
    tape.joint_loads.clear();
    tape.disturbance_values.clear();
    tape.controller_values.clear();
  }
  plant_.step(input_);
  const long long k = s_.step;
  if (progress_ && k >= next_progress_) {
    progress_(static_cast<double>(k) / static_cast<double>(total_steps_));
    next_progress_ += std::max<long long>(1, total_steps_ / 100);
  }
}

bool RunLoop::advance() {
  if (ended_) return false;
  if (awaiting_answer_) {
    awaiting_answer_ = false;
    finish_step();
    ++s_.step;
  }
  for (;; ++s_.step) {
    const long long k = s_.step;
    while (next_capture_ != capture_.steps.end() && *next_capture_ == k) {
      capture_.on_state(captured());
      ++next_capture_;
    }
    t_ = static_cast<double>(k) * dt_;
    state_ = plant_.state();
    if (!finite(state_)) return end(RunStatus::diverged, "the plant state became non-finite");
    // At the engine's velocity clamp the engine no longer integrates the model's equations: report
    // it, never a "completed" run of clamped motion (a non-physical model, a runaway force).
    if (std::abs(state_.x_dot) >= velocity_limit_ || std::abs(state_.theta_dot) >= velocity_limit_) {
      return end(RunStatus::diverged, velocity_clamp_message(state_, velocity_limit_));
    }
    sensors_.observe(t_, state_);
    if (k == total_steps_) return end(RunStatus::completed, "");
    if (std::abs(state_.theta) > config_.fall_angle) return end(RunStatus::fell, "|theta| exceeded the fall angle");
    if (state_.x <= config_.track_lower + config_.track_margin ||
        state_.x >= config_.track_upper - config_.track_margin) {
      return end(RunStatus::track_limit, "the cart reached the end of its track");
    }
    if (interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed)) {
      return end(RunStatus::interrupted, "interrupted");
    }
    if (k == next_update_) {
      next_update_ += config_.control_steps;
      s_.sensed = sensors_.read();
      // As for a non-finite force (ControllerFault): the run ends `diverged`, saying which channel,
      // before any controller sees the value.
      if (!finite(s_.sensed)) return end(RunStatus::diverged, non_finite_sensed_message(s_.sensed));
      awaiting_answer_ = true;
      return true;
    }
    finish_step();
  }
}

}  // namespace cartpole
