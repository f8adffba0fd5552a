// Configuration of the PCT-RBFN controller (controller.md). Every choice the paper leaves open is a
// field here, with the canonical default of controller.md; field names equal the scenario keys
// (`controller.<name>`). validate() throws cartpole::Error naming the field.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/controllers/config_field.h"

namespace cartpole {

// The robust term u_r of (26) and the eta_hat law that goes with it.
enum class RobustTerm {
  tanh,           // u_r = eta_hat tanh(sigma3 / epsilon), d eta_hat/dt = r3 |sigma3| (default)
  sign,           // u_r = eta_hat sgn(sigma3), d eta_hat/dt = r3 |sigma3| (what the proof needs)
  sat,            // u_r = eta_hat sat(sigma3 / epsilon), d eta_hat/dt = r3 |sigma3|
  paper_printed,  // u_r = |sigma3| eta_hat, d eta_hat/dt = r3 sigma3 (the paper as printed)
};
std::string to_string(RobustTerm term);
// Throws cartpole::Error naming `field` for an unknown name.
RobustTerm robust_term_from_string(std::string_view field, std::string_view name);

// A signal the RBFN can take as an input: the errors of (9).
enum class RbfInput { zeta1, theta, theta_dot };
std::string to_string(RbfInput input);
RbfInput rbf_input_from_string(std::string_view field, std::string_view name);

// n centres on the diagonal (c, ..., c) of an `inputs`-dimensional space, c evenly spaced in
// [lo, hi]: the canonical layout is diagonal_centres(5, 2, -1, 1).
std::vector<std::vector<double>> diagonal_centres(int n, int inputs, double lo, double hi);

struct PctRbfnConfig {
  double dt = 1e-3;  // s, control period: forward-Euler step of zeta1 and the adaptive laws

  // Gains (30).
  double r1 = 10.0;  // adaptation rate of P_hat (23)
  double r2 = 5.0;   // adaptation rate of T_hat (23)
  double r3 = 4.0;   // adaptation rate of eta_hat (23), corrected
  double k1 = 12.0;  // cascade gain (10)
  double k2 = 9.0;   // cascade gain (13)
  double k3 = 6.0;   // cascade gain (16), (29)

  // RBFN (1): inputs z, centres c_j (rbf_nodes rows x rbf_inputs.size() columns), width b.
  std::vector<RbfInput> rbf_inputs = {RbfInput::theta, RbfInput::theta_dot};
  int rbf_nodes = 5;
  std::vector<std::vector<double>> rbf_centres = diagonal_centres(5, 2, -1.0, 1.0);
  double rbf_width = 1.0;  // b

  // Initial adaptive state: every P_hat_j(0), every T_hat_j(0), eta_hat(0).
  double initial_p_weight = 0.0;
  double initial_t_weight = 1.0;  // g_hat(0) = sum_j h_j(z0) ~ 3.25 at theta0 = 0.2
  double initial_eta_hat = 0.0;

  RobustTerm robust_term = RobustTerm::tanh;
  double epsilon = 0.05;  // rad/s, boundary-layer width of tanh / sat (sigma3 is in rad/s)

  // g_hat protection (controller.md): divisor clamp max(g_hat, ghat_min) and discrete projection
  // of the T_hat update that keeps g_hat >= ghat_min.
  double ghat_min = 1.0;  // N^-1 rad/s^2, a known lower bound of the true g for |theta| <= 1.1
  bool ghat_clamp = true;
  bool ghat_projection = true;

  // Extensions for a real rig (docs/controller-extensions.md), each off by default so the paper's
  // behaviour and goldens stay as they are.
  // Cart regulation: an outer loop that sets the angle reference the cascade tracks (the paper's
  // ζ_d, zero there). From the sensed cart state, r = sat(−(outer_kx·x + outer_kv·ẋ),
  // ±outer_theta_limit); θ_d is r through a first-order low-pass of time constant
  // outer_filter_time_constant, and the cascade tracks θ_d and its derivative. Holding the pole at
  // θ_d accelerates the cart by g·θ_d − L·θ̈_d (L = J_pivot/(m·l), the pole's non-minimum-phase
  // zero at sqrt(g/L)), so the filter must satisfy outer_filter_time_constant > L·outer_kv or the
  // loop is unstable (docs/controller-extensions.md has the design). Defaults: outer poles at
  // −1.96 ± 1.45j and −1.48 rad/s on Table 1, 3x below the cascade's slowest (−6).
  bool outer_loop = false;
  double outer_kx = 0.15;                  // rad/m
  double outer_kv = 0.20;                  // rad·s/m
  double outer_filter_time_constant = 0.3; // s
  double outer_theta_limit = 0.15;         // rad
  // Robust adaptation of η̂ (23): a dead zone (no adaptation while |σ3| <= eta_dead_zone),
  // σ-modification (d η̂/dt gains −eta_leakage·η̂) and a projection onto [0, eta_max].
  double eta_dead_zone = 0.0;      // rad/s; 0: off
  double eta_leakage = 0.0;        // 1/s; 0: off
  double eta_max = std::numeric_limits<double>::infinity();  // rad/s^2; inf: off
  // σ-modification of the RBF weights toward their initial values (the same rate for P̂ and T̂).
  double weight_leakage = 0.0;     // 1/s; 0: off
  // Coulomb friction feedforward on the cart: F += friction_compensation·tanh(ẋ/friction_velocity),
  // from the sensed ẋ (the smooth sign keeps noise on ẋ ≈ 0 from chattering the force).
  double friction_compensation = 0.0;  // N; 0: off
  double friction_velocity = 0.01;     // m/s

  // The paper as printed: robust term |sigma3| eta_hat with d eta_hat/dt = r3 sigma3, no clamp,
  // no projection. With it, g_hat crosses zero within a few ms at theta0 = 0.2 (the erratum).
  static PctRbfnConfig paper_literal();

  // Throws cartpole::Error naming the first bad field.
  void validate() const;
  // With the outer loop on: throws cartpole::Error naming outer_kx or outer_filter_time_constant
  // when the plant makes the outer loop unstable (docs/controller-extensions.md: with L =
  // J_pivot/(m·l), stability needs L·outer_kx < 1, outer_filter_time_constant > L·outer_kv and
  // (1 − L·k_x)·k_v > (τ_f − L·k_v)·k_x).
  void validate_on_plant(const NominalCartPole& plant) const;
};

// The table of fields, for setting by name from a scenario and for dumping the resolved config.
const std::vector<ConfigField<PctRbfnConfig>>& pct_rbfn_config_fields();

}  // namespace cartpole
