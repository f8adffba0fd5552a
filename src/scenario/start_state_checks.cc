#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/scenario/scenario_sections.h"

namespace cartpole {

// Where the run starts must be a state it can run from: a start past the fall angle or off the
// track ends the run at t = 0 (as `fell` or `track_limit`, which reads as the controller's doing),
// and a pole joint's limits the closed-form plant does not enforce would part it from the model.
void require_start_inside_limits(const Scenario& s, const StartWhere& where, bool enforces_joint_limits) {
  const double theta = s.initial_state.theta, x = s.initial_state.x;
  if (std::abs(theta) > s.fall_angle) {
    throw Error(where.theta + ": " + format_double(theta) + " rad is beyond termination.fall_angle = " +
                format_double(s.fall_angle) + " rad: the run would end 'fell' at t = 0");
  }
  const Joint& cart = s.model.cart_joint_description();
  if (cart.limits) {
    // The simulator's test (track_limit when x is within track_margin of an end).
    const double lower = s.model.track_lower() + s.track_margin, upper = s.model.track_upper() - s.track_margin;
    if (!(x > lower && x < upper)) {
      throw Error(where.x + ": " + format_double(x) + " m is off the track: the cart joint '" + cart.name +
                  "' allows " + format_double(cart.limits->lower) + " to " + format_double(cart.limits->upper) +
                  " m, less termination.track_margin = " + format_double(s.track_margin) +
                  " m at each end: the run would end 'track_limit' at t = 0");
    }
  }
  const Joint& pole = s.model.pole_joint_description();
  if (pole.type != JointType::revolute || !pole.limits) return;
  const double lower = pole.limits->lower, upper = pole.limits->upper;
  const double q = s.model.pole_angle.joint_angle(theta);
  const std::string limits = "the pole joint '" + pole.name + "' allows joint angles " + format_double(lower) +
                             " to " + format_double(upper) + " rad";
  if (q < lower || q > upper) {
    throw Error(where.theta + ": " + format_double(theta) + " rad is the joint angle " + format_double(q) +
                " rad, outside the joint's limits: " + limits);
  }
  // The joint angles the run can visit before it ends as fell: theta in [-fall_angle, fall_angle].
  const double q_a = s.model.pole_angle.joint_angle(-s.fall_angle), q_b = s.model.pole_angle.joint_angle(s.fall_angle);
  const bool reaches_a_stop = std::min(q_a, q_b) < lower || std::max(q_a, q_b) > upper;
  if (reaches_a_stop && !enforces_joint_limits) {
    throw Error(where.fall_angle + ": with fall_angle = " + format_double(s.fall_angle) +
                " rad the pole can reach its stops (" + limits +
                "), which the " + s.engine + " engine does not enforce: lower the fall angle to within the limits, make "
                "the joint continuous, or use engine: bullet");
  }
}


}  // namespace cartpole
