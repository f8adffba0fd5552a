// Test helper: a tape like the simulator's (a row every dt) with a known, smooth motion and one
// disturbance column that is on over a window.
#pragma once

#include <cmath>

#include "cartpole/core/tape.h"

namespace cartpole::testing {

inline Tape synthetic_tape(double duration, double dt, bool with_disturbance) {
  Tape tape;
  const long steps = std::lround(duration / dt);
  if (with_disturbance) tape.disturbance_columns = {"phi [rad/s^2]"};
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    JointState q;
    q.x = 2.0 * t;
    q.x_dot = 2.0;
    q.theta = 0.2 * std::cos(3.0 * t);
    q.theta_dot = -0.6 * std::sin(3.0 * t);
    tape.t.push_back(t);
    tape.true_state.push_back(q);
    tape.sensed.push_back({t, q.x, q.x_dot, q.theta, q.theta_dot});
    tape.force_command.push_back(5.0 * std::sin(t));
    tape.force_applied.push_back(5.0 * std::sin(t));
    tape.actuator_limiting.push_back(0);
    if (with_disturbance) tape.disturbance_values.push_back(t >= 0.25 && t < 0.75 ? 10.0 : 0.0);
  }
  return tape;
}

}  // namespace cartpole::testing
