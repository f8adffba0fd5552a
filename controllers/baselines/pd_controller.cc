#include "controllers/baselines/pd_controller.h"

#include "cartpole/controllers/table_controller_type.h"

#include <cmath>

namespace cartpole {

void PdConfig::validate() const {
  require_finite("kp_theta", kp_theta, "N/rad");
  require_finite("kd_theta", kd_theta, "N s/rad");
  require_finite("kp_x", kp_x, "N/m");
  require_finite("kd_x", kd_x, "N s/m");
}

const std::vector<ConfigField<PdConfig>>& pd_config_fields() {
  using C = PdConfig;
  static const std::vector<ConfigField<C>> fields = {
      real_field<C>("kp_theta", "N/rad", "proportional gain on theta", &C::kp_theta),
      real_field<C>("kd_theta", "N s/rad", "derivative gain on theta", &C::kd_theta),
      real_field<C>("kp_x", "N/m", "proportional gain on the cart position", &C::kp_x),
      real_field<C>("kd_x", "N s/m", "derivative gain on the cart velocity", &C::kd_x),
  };
  return fields;
}

PdController::PdController(const PdConfig& config) : config_(config) {
  config_.validate();
  reset();
}

void PdController::reset() { last_.assign(channel_names().size(), 0.0); }

double PdController::update(const SensedState& sensed) {
  const double terms[4] = {config_.kp_theta * sensed.theta, config_.kd_theta * sensed.theta_dot,
                           config_.kp_x * sensed.x, config_.kd_x * sensed.x_dot};
  const double force = terms[0] + terms[1] + terms[2] + terms[3];
  if (!std::isfinite(force)) {
    throw ControllerFault("pd at t = " + format_real(sensed.t) + " s: force is not finite (theta " +
                          format_real(sensed.theta) + ", theta_dot " + format_real(sensed.theta_dot) +
                          ", x " + format_real(sensed.x) + ", x_dot " + format_real(sensed.x_dot) + ")");
  }
  for (int i = 0; i < 4; ++i) last_[static_cast<std::size_t>(i)] = terms[i];
  last_[4] = force;
  return force;
}

const std::vector<std::string>& PdController::channel_names() const {
  static const std::vector<std::string> names = {"force_theta", "force_theta_dot", "force_x",
                                                 "force_x_dot", "force"};
  return names;
}

std::vector<double> PdController::channel_values() const { return last_; }

std::optional<ControllerSnapshot> PdController::snapshot() const { return ControllerSnapshot{type(), last_}; }

void PdController::restore(const ControllerSnapshot& snapshot) {
  check_snapshot_shape(snapshot, type(), last_.size());
  last_ = snapshot.values;
}

ControllerType pd_controller_type() {
  return table_controller_type<PdConfig, PdController>(
      "pd", "PD feedback on the pole angle (and optionally the cart)", pd_config_fields());
}

}  // namespace cartpole
