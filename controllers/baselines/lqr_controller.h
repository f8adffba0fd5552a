// LQR baseline: full state feedback F = -K s on s = [x, x_dot, theta, theta_dot], designed on the
// cart-pole linearized about upright from the controller's own nominal parameters. Continuous
// design: K = R^-1 B^T P with P from the CARE; discrete design at the control period dt (ZOH):
// K = (R + Bd^T P Bd)^-1 Bd^T P Ad with P from the DARE. The cost is integral of s^T Q s + R F^2.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/controllers/config_field.h"
#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/controller_registry.h"

namespace cartpole {

enum class LqrDesign { continuous, discrete };
std::string to_string(LqrDesign design);

struct LqrConfig {
  double dt = 1e-3;  // s, control period; the discrete design is made at it
  LqrDesign design = LqrDesign::continuous;
  NominalCartPole nominal;  // Table 1 defaults
  // Q = diag(q_x, q_x_dot, q_theta, q_theta_dot), R = r.
  double q_x = 10.0;
  double q_x_dot = 1.0;
  double q_theta = 100.0;
  double q_theta_dot = 1.0;
  double r = 1.0;

  void validate() const;  // throws cartpole::Error naming the field
};

const std::vector<ConfigField<LqrConfig>>& lqr_config_fields();

class LqrController final : public Controller {
 public:
  // Validates the configuration and solves the Riccati equation; throws cartpole::Error if the
  // residual exceeds 1e-9 (relative) or there is no stabilizing solution.
  explicit LqrController(const LqrConfig& config);

  std::string type() const override { return "lqr"; }
  void reset() override;
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override;
  std::vector<double> channel_values() const override;
  void write_channel_values(std::vector<double>& out) const override { out = last_; }
  // Stateless but for the last update's channel values, which are the snapshot.
  std::optional<ControllerSnapshot> snapshot() const override;
  void restore(const ControllerSnapshot& snapshot) override;
  std::optional<std::array<double, 4>> linear_state_feedback() const override {
    return std::array<double, 4>{gain_[0], gain_[1], gain_[2], gain_[3]};
  }

  const LqrConfig& config() const { return config_; }
  const LinearCartPole& linear_model() const { return linear_; }
  const Eigen::RowVector4d& gain() const { return gain_; }          // K
  const Eigen::Matrix4d& riccati_solution() const { return riccati_solution_; }  // P
  double riccati_relative_residual() const { return riccati_residual_; }
  // Eigenvalues of A - B K (continuous design) or Ad - Bd K (discrete design).
  Eigen::Vector4cd closed_loop_eigenvalues() const;

 private:
  LqrConfig config_;
  LinearCartPole linear_;
  Eigen::Matrix4d Ad_ = Eigen::Matrix4d::Identity();
  Eigen::Vector4d Bd_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d riccati_solution_;
  Eigen::RowVector4d gain_;
  double riccati_residual_ = 0.0;
  std::vector<double> last_;  // per-state force contributions and the total
};

// The registry entry (controllers/builtin_controllers.cc).
ControllerType lqr_controller_type();

}  // namespace cartpole
