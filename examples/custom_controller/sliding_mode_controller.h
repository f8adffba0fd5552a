// A sliding-mode balancing controller written outside cartpole, against its installed headers only.
//
// Sliding surface on the pole: s = theta_dot + lambda theta; on s = 0 the angle decays as
// exp(-lambda t). Linearized about upright from its nominal (the scenario's model by default)
// (cartpole::linearize_upright), theta_ddot = a theta - b F with a, b > 0 (F > 0 pushes the pole
// back toward -x), so s_dot = a theta + lambda theta_dot - b F. Asking for the reaching law
// s_dot = -k s - eta sat(s / phi) gives
//   F = (a theta + lambda theta_dot + k s + eta sat(s / phi)) / b  +  k_x x + k_x_dot x_dot.
// sat() is the boundary layer: inside |s| < phi the switching term is linear, so the force does not
// chatter at the control rate; eta is the margin for what the nominal model gets wrong.
// The cart term is weak on purpose: a cart at x > 0 adds F > 0, which the pole loop answers by
// leaning the pole toward -x, and the leaning pole then draws the cart back toward 0. It acts like
// a small disturbance to the fast pole loop, which is why its gains stay well below the pole's.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/controllers/config_field.h"
#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/table_controller_type.h"

namespace example {

struct SlidingModeConfig {
  double lambda = 5.0;          // 1/s, slope of the surface
  double reaching_gain = 10.0;  // k, 1/s
  double switching_gain = 3.0;  // eta, rad/s^2
  double boundary_layer = 0.1;  // phi, rad/s
  double k_x = 1.5;             // N/m
  double k_x_dot = 4.0;         // N s/m
  // The nominal plant: in a scenario, the scenario's model unless controller.nominal says
  // otherwise (table_controller_type's last argument opts in; docs/models.md). Table 1 by default.
  cartpole::NominalCartPole nominal;

  // Throws cartpole::Error naming the field, its unit and the value found.
  void validate() const {
    cartpole::require_positive("lambda", lambda, "1/s");
    cartpole::require_non_negative("reaching_gain", reaching_gain, "1/s");
    cartpole::require_non_negative("switching_gain", switching_gain, "rad/s^2");
    cartpole::require_positive("boundary_layer", boundary_layer, "rad/s");
    cartpole::require_finite("k_x", k_x, "N/m");
    cartpole::require_finite("k_x_dot", k_x_dot, "N s/m");
    cartpole::validate_nominal(nominal);
  }
};

// The field table: what a scenario may set as controller.<name>, with units and meanings.
inline const std::vector<cartpole::ConfigField<SlidingModeConfig>>& sliding_mode_config_fields() {
  using C = SlidingModeConfig;
  using cartpole::real_field;
  static const std::vector<cartpole::ConfigField<C>> fields = {
      real_field<C>("lambda", "1/s", "slope of the sliding surface s = theta_dot + lambda theta", &C::lambda),
      real_field<C>("reaching_gain", "1/s", "k: linear part of the reaching law s_dot = -k s - eta sat(s/phi)",
                    &C::reaching_gain),
      real_field<C>("switching_gain", "rad/s^2", "eta: switching part of the reaching law", &C::switching_gain),
      real_field<C>("boundary_layer", "rad/s", "phi: |s| below which the switching term is linear",
                    &C::boundary_layer),
      real_field<C>("k_x", "N/m", "weak cart position term", &C::k_x),
      real_field<C>("k_x_dot", "N s/m", "weak cart velocity term", &C::k_x_dot),
  };
  return fields;
}

class SlidingModeController final : public cartpole::Controller {
 public:
  explicit SlidingModeController(const SlidingModeConfig& config) : config_(config) {
    config_.validate();
    const cartpole::LinearCartPole linear = cartpole::linearize_upright(config_.nominal);
    theta_gain_ = linear.A(3, 2);  // a
    force_gain_ = -linear.B(3);    // b
    if (!(theta_gain_ > 0.0) || !(force_gain_ > 0.0)) {
      throw cartpole::Error("sliding_mode: the nominal model gives theta_ddot = " + cartpole::format_real(theta_gain_) +
                            " theta - " + cartpole::format_real(force_gain_) +
                            " F; expected both coefficients positive (an upright pole that a cart force can right)");
    }
    reset();
  }

  std::string type() const override { return "sliding_mode"; }
  void reset() override { last_.assign(channel_names().size(), 0.0); }

  double update(const cartpole::SensedState& sensed) override {
    const double s = sensed.theta_dot + config_.lambda * sensed.theta;
    const double saturated = std::clamp(s / config_.boundary_layer, -1.0, 1.0);
    const double equivalent = (theta_gain_ * sensed.theta + config_.lambda * sensed.theta_dot) / force_gain_;
    const double reaching = config_.reaching_gain * s / force_gain_;
    const double switching = config_.switching_gain * saturated / force_gain_;
    const double cart = config_.k_x * sensed.x + config_.k_x_dot * sensed.x_dot;
    const double force = equivalent + reaching + switching + cart;
    if (!std::isfinite(force)) {
      throw cartpole::ControllerFault("sliding_mode at t = " + cartpole::format_real(sensed.t) +
                                      " s: force is not finite (theta " + cartpole::format_real(sensed.theta) +
                                      ", theta_dot " + cartpole::format_real(sensed.theta_dot) + ")");
    }
    last_ = {s, equivalent, reaching, switching, cart, force};
    return force;
  }

  const std::vector<std::string>& channel_names() const override {
    static const std::vector<std::string> names = {"surface",          "force_equivalent", "force_reaching",
                                                   "force_switching", "force_cart",       "force"};
    return names;
  }
  std::vector<double> channel_values() const override { return last_; }

 private:
  SlidingModeConfig config_;
  double theta_gain_ = 0.0;  // a, 1/s^2
  double force_gain_ = 0.0;  // b, rad/(s^2 N)
  std::vector<double> last_;
};

// The registry entry: `controller: {type: sliding_mode, lambda: ..., ...}` in a scenario file.
inline cartpole::ControllerType sliding_mode_controller_type() {
  return cartpole::table_controller_type<SlidingModeConfig, SlidingModeController>(
      "sliding_mode", "sliding-mode balancing with a boundary layer and a weak cart term (example)",
      sliding_mode_config_fields(), {}, &SlidingModeConfig::nominal);
}

}  // namespace example
