#include "cartpole/sim/simulator.h"

#include <cmath>
#include <sstream>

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
  RunResult result;
  Tape& tape = result.tape;
  const double dt = plant_.dt();
  const double velocity_limit = plant_.velocity_limit();
  // Steps are counted, never accumulated, so t_k = k·dt exactly and the end time is exact.
  const long long total_steps = std::llround(config_.duration / dt);
  tape.disturbance_columns = disturbances_.column_names();
  tape.disturbance_schedules = disturbances_.schedules();
  // Every stateful part starts from its initial state, so two runs on the same objects give the
  // same tape (the plant's state is set from `initial` below).
  tape.controller_channels = controller_.channel_names();
  controller_.reset();
  sensors_.reset();
  actuator_.reset();
  const bool streaming = config_.chunk_rows > 0;
  const size_t reserve = streaming ? config_.chunk_rows : static_cast<size_t>(total_steps + 1);
  tape.t.reserve(reserve);
  tape.true_state.reserve(reserve);
  tape.sensed.reserve(reserve);
  tape.force_command.reserve(reserve);
  tape.force_applied.reserve(reserve);
  tape.actuator_limiting.reserve(reserve);
  tape.joint_loads.reserve(reserve);
  tape.disturbance_values.reserve(reserve * tape.disturbance_columns.size());
  tape.controller_values.reserve(reserve * tape.controller_channels.size());

  plant_.set_state(initial);
  double command = 0.0;
  SensedState sensed{};
  std::vector<double> channels(tape.controller_channels.size(), 0.0);
  std::vector<double> magnitudes(tape.disturbance_columns.size(), 0.0);
  PlantInput input;
  long long next_progress = 0;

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
    return result;
  };

  for (long long k = 0;; ++k) {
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
