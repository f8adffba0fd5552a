// PD baseline: F = kp_theta theta + kd_theta theta_dot + kp_x x + kd_x x_dot (N along +x).
// With theta positive toward +x, a positive theta needs F > 0 (the cart runs under the pole), so
// the theta gains are positive; kp_theta must exceed (M + m) g0 (6.86 N/rad on Table 1) for the
// pole to be stabilized. The cart terms are off by default: PD on theta alone lets the cart drift.
// It is stateless: no integrator, so the control period does not enter.
#pragma once

#include <string>
#include <vector>

#include "cartpole/controllers/config_field.h"
#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/controller_registry.h"

namespace cartpole {

struct PdConfig {
  double kp_theta = 40.0;  // N/rad
  double kd_theta = 4.0;   // N s/rad
  double kp_x = 0.0;       // N/m
  double kd_x = 0.0;       // N s/m

  void validate() const;  // throws cartpole::Error naming the field
};

const std::vector<ConfigField<PdConfig>>& pd_config_fields();

class PdController final : public Controller {
 public:
  explicit PdController(const PdConfig& config);

  std::string type() const override { return "pd"; }
  void reset() override;
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override;
  std::vector<double> channel_values() const override;
  void write_channel_values(std::vector<double>& out) const override { out = last_; }
  // Stateless but for the last update's channel values, which are the snapshot.
  std::optional<ControllerSnapshot> snapshot() const override;
  void restore(const ControllerSnapshot& snapshot) override;
  // F = kp_x x + kd_x x_dot + kp_theta theta + kd_theta theta_dot is -K s with K = -[kp_x, kd_x, kp_theta, kd_theta].
  std::optional<std::array<double, 4>> linear_state_feedback() const override {
    return std::array<double, 4>{-config_.kp_x, -config_.kd_x, -config_.kp_theta, -config_.kd_theta};
  }

  const PdConfig& config() const { return config_; }

 private:
  PdConfig config_;
  std::vector<double> last_;
};

// The registry entry (controllers/builtin_controllers.cc).
ControllerType pd_controller_type();

}  // namespace cartpole
