// The PCT-RBFN controller of Rahmani et al. (2021) as corrected in controller.md: passivity
// cascade (9)-(16), RBFN estimates f_hat, g_hat (1), control law (29), adaptive laws (23) with
// d eta_hat/dt = r3 |sigma3|, robust term (26) as eta_hat * sgn-like(sigma3), and the g_hat
// protection (divisor clamp and discrete projection). Discrete: one forward-Euler step of the
// controller's own states (zeta1 = integral of theta, P_hat, T_hat, eta_hat) per control period.
//
// It works in the paper's convention, theta_ddot = f + g u + phi with g > 0, where u = -F,
// and returns the cart force F = -u.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/controller_registry.h"
#include "controllers/pct_rbfn/pct_rbfn_config.h"
#include "controllers/pct_rbfn/rbf_network.h"

namespace cartpole {

// The internal signals of one update, in the order of PctRbfnController::channel_names().
// Adaptive states (zeta1, eta_hat, P_norm, T_norm) are the values the update used, i.e. before its
// own forward-Euler step.
struct PctRbfnSignals {
  double zeta1 = 0.0;    // rad s, integral of theta (virtual state, nu1)
  double sigma1 = 0.0;   // (10)
  double sigma2 = 0.0;   // (13)
  double sigma3 = 0.0;   // (16), rad/s
  double f_hat = 0.0;    // rad/s^2, P_hat^T h
  double g_hat = 0.0;    // N^-1 rad/s^2, T_hat^T h
  double divisor = 0.0;  // what (29) divided by: max(g_hat, ghat_min) with the clamp, else g_hat
  double u_r = 0.0;      // robust term (26), rad/s^2
  double eta_hat = 0.0;  // rad/s^2
  double u = 0.0;        // N, control (29) in the paper's convention
  double force = 0.0;    // N, F = -u along +x
  double clamp_active = 0.0;       // 1 when the clamp replaced g_hat by ghat_min
  double projection_active = 0.0;  // 1 when the projection cut the T_hat update short
  double P_norm = 0.0;   // ||P_hat||
  double T_norm = 0.0;   // ||T_hat||
  double theta_ref = 0.0;      // rad, the angle reference theta_d (0 without the outer loop)
  double theta_ref_dot = 0.0;  // rad/s, its derivative (0 without the outer loop)
};

class PctRbfnController final : public Controller {
 public:
  // Validates the configuration (throws cartpole::Error naming the field) and resets.
  explicit PctRbfnController(const PctRbfnConfig& config);

  std::string type() const override { return "pct_rbfn"; }
  void reset() override;
  // Throws ControllerFault for a non-finite sensed theta/theta_dot, a non-finite u, or, with the
  // clamp off, a divisor g_hat <= 0 (a g estimate of the wrong sign: the paper_literal erratum).
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override;
  std::vector<double> channel_values() const override;
  void write_channel_values(std::vector<double>& out) const override;
  // zeta1, eta_hat, the outer loop's filter, P_hat, T_hat and the last update's signals.
  std::optional<ControllerSnapshot> snapshot() const override;
  void restore(const ControllerSnapshot& snapshot) override;

  const PctRbfnConfig& config() const { return config_; }
  const RbfNetwork& network() const { return network_; }
  const PctRbfnSignals& last_signals() const { return last_; }
  // The controller's own state after the most recent update.
  double zeta1() const { return zeta1_; }
  const Eigen::VectorXd& p_hat() const { return p_hat_; }
  const Eigen::VectorXd& t_hat() const { return t_hat_; }
  double eta_hat() const { return eta_hat_; }

 private:
  double robust_term(double sigma3) const;        // u_r of (26)
  double eta_hat_rate(double sigma3) const;       // d eta_hat/dt of (23), with the robust options
  // The outer loop's unfiltered reference sat(-(kx x + kv x_dot)).
  double outer_loop_command(const SensedState& sensed) const;
  [[noreturn]] void fault(const SensedState& sensed, const std::string& what) const;

  PctRbfnConfig config_;
  RbfNetwork network_;
  // -expm1(-dt/tau): the outer loop's low-pass over one control period, a constant of the config.
  double outer_filter_gain_;
  double zeta1_ = 0.0;
  Eigen::VectorXd p_hat_;
  Eigen::VectorXd t_hat_;
  double eta_hat_ = 0.0;
  // The outer loop's low-pass state theta_d; unset until the first update, which starts the
  // filter at its input (no start transient for a cart that starts off centre).
  double theta_ref_ = 0.0;
  bool theta_ref_started_ = false;
  PctRbfnSignals last_;
  // Scratch of update(), kept between calls so a control period allocates nothing.
  Eigen::VectorXd rbf_input_;    // z
  Eigen::VectorXd activations_;  // h(z)
  Eigen::VectorXd delta_t_hat_;
};

// The registry entry (controllers/builtin_controllers.cc).
ControllerType pct_rbfn_controller_type();

}  // namespace cartpole
