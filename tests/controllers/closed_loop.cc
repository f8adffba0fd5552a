#include "tests/controllers/closed_loop.h"

#include <cmath>
#include <stdexcept>

namespace cartpole::testing {

ClosedLoopRun run_closed_loop(Controller& controller, Plant& plant, const ClosedLoopOptions& options) {
  const double steps_per_control = options.control_period / plant.dt();
  const long plant_steps = std::lround(steps_per_control);
  if (plant_steps < 1 || std::abs(steps_per_control - static_cast<double>(plant_steps)) > 1e-9) {
    throw std::invalid_argument("control period must be an integer multiple of the plant step");
  }
  const long controls = std::lround(options.duration / options.control_period);

  ClosedLoopRun run;
  run.control_period = options.control_period;
  run.samples.reserve(static_cast<std::size_t>(controls));
  plant.set_state(options.initial);
  controller.reset();
  long plant_step = 0;
  for (long k = 0; k < controls; ++k) {
    const JointState q = plant.state();
    const double t = static_cast<double>(k) * options.control_period;
    const double force = controller.update(SensedState{t, q.x, q.x_dot, q.theta, q.theta_dot});
    run.samples.push_back({t, q, force, controller.channel_values()});
    for (long i = 0; i < plant_steps; ++i, ++plant_step) {
      PlantInput input;
      input.cart_force = force;
      if (options.pole_torque) input.pole_joint_torque = options.pole_torque(static_cast<double>(plant_step) * plant.dt());
      plant.step(input);
    }
  }
  run.final_state = plant.state();
  return run;
}

double paper_case2_pole_torque(double t) {
  const double M = 0.5, m = 0.2, l = 0.5, phi = 10.0;
  // Half-open windows, with a margin far below the step so t = k * dt rounding cannot shift them.
  const double margin = 1e-9;
  const bool on = (t >= 2.5 - margin && t < 7.5 - margin) || (t >= 12.5 - margin && t < 17.5 - margin);
  return on ? phi * m * l * l * (4.0 / 3.0 - m / (M + m)) : 0.0;
}

ClosedLoopMetrics closed_loop_metrics(const ClosedLoopRun& run) {
  ClosedLoopMetrics metrics;
  const double dt = run.control_period;
  const double theta0_sign = run.samples.front().state.theta >= 0.0 ? 1.0 : -1.0;
  double sum_squares = 0.0;
  for (const ClosedLoopSample& s : run.samples) {
    const double theta = s.state.theta;
    if (-theta0_sign * theta > metrics.undershoot) {
      metrics.undershoot = -theta0_sign * theta;
      metrics.undershoot_time = s.t;
    }
    sum_squares += theta * theta;
    metrics.iae_theta += std::abs(theta) * dt;
    metrics.max_abs_u = std::max(metrics.max_abs_u, std::abs(s.force));
    metrics.integral_u_squared += s.force * s.force * dt;
  }
  metrics.ise_theta = sum_squares * dt;
  metrics.rms_theta = std::sqrt(sum_squares / static_cast<double>(run.samples.size()));
  metrics.final_x = run.final_state.x;
  metrics.final_x_dot = run.final_state.x_dot;
  return metrics;
}

double peak_abs_theta(const ClosedLoopRun& run, double t0, double t1) {
  double peak = 0.0;
  for (const ClosedLoopSample& s : run.samples) {
    if (s.t >= t0 - 1e-9 && s.t < t1 - 1e-9) peak = std::max(peak, std::abs(s.state.theta));
  }
  return peak;
}

}  // namespace cartpole::testing
