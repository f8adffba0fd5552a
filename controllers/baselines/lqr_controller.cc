#include "controllers/baselines/lqr_controller.h"

#include "cartpole/controllers/table_controller_type.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "controllers/baselines/riccati.h"

namespace cartpole {
namespace {

constexpr double kMaxRiccatiResidual = 1e-9;

const LqrConfig& validated(const LqrConfig& config) {
  config.validate();
  return config;
}

LqrDesign lqr_design_from_string(std::string_view text) {
  if (text == "continuous") return LqrDesign::continuous;
  if (text == "discrete") return LqrDesign::discrete;
  throw_field_error("design", "expected continuous or discrete, got '" + std::string(text) + "'");
}

}  // namespace

std::string to_string(LqrDesign design) {
  return design == LqrDesign::continuous ? "continuous" : "discrete";
}

void LqrConfig::validate() const {
  require_positive("dt", dt, "s");
  validate_nominal(nominal);
  require_non_negative("q_x", q_x, "1/m^2");
  require_non_negative("q_x_dot", q_x_dot, "s^2/m^2");
  require_non_negative("q_theta", q_theta, "1/rad^2");
  require_non_negative("q_theta_dot", q_theta_dot, "s^2/rad^2");
  require_positive("r", r, "1/N^2");
}

const std::vector<ConfigField<LqrConfig>>& lqr_config_fields() {
  using C = LqrConfig;
  static const std::vector<ConfigField<C>> fields = {
      real_field<C>("dt", "s", "control period; the discrete design is made at it", &C::dt),
      {"design", "", "continuous (CARE) or discrete (DARE at dt, zero-order hold)",
       [](C& c, std::string_view text) { c.design = lqr_design_from_string(text); },
       [](const C& c) { return to_string(c.design); }},
      real_field<C>("q_x", "1/m^2", "state cost on x", &C::q_x),
      real_field<C>("q_x_dot", "s^2/m^2", "state cost on x_dot", &C::q_x_dot),
      real_field<C>("q_theta", "1/rad^2", "state cost on theta", &C::q_theta),
      real_field<C>("q_theta_dot", "s^2/rad^2", "state cost on theta_dot", &C::q_theta_dot),
      real_field<C>("r", "1/N^2", "input cost on F", &C::r),
  };
  return fields;
}

LqrController::LqrController(const LqrConfig& config)
    : config_(validated(config)), linear_(linearize_upright(config_.nominal)) {
  const Eigen::Matrix4d Q =
      Eigen::Vector4d(config_.q_x, config_.q_x_dot, config_.q_theta, config_.q_theta_dot).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, config_.r);
  Eigen::MatrixXd P;
  if (config_.design == LqrDesign::continuous) {
    P = solve_continuous_riccati(linear_.A, linear_.B, Q, R);
    riccati_residual_ = continuous_riccati_relative_residual(linear_.A, linear_.B, Q, R, P);
    gain_ = (R.inverse() * linear_.B.transpose() * P);
  } else {
    Eigen::MatrixXd Ad, Bd;
    discretize_zero_order_hold(linear_.A, linear_.B, config_.dt, Ad, Bd);
    Ad_ = Ad;
    Bd_ = Bd;
    P = solve_discrete_riccati(Ad, Bd, Q, R);
    riccati_residual_ = discrete_riccati_relative_residual(Ad, Bd, Q, R, P);
    gain_ = (R + Bd.transpose() * P * Bd).inverse() * Bd.transpose() * P * Ad;
  }
  riccati_solution_ = P;
  if (!(riccati_residual_ <= kMaxRiccatiResidual)) {
    throw Error("lqr: the Riccati solution's relative residual " + format_real(riccati_residual_) +
                " exceeds " + format_real(kMaxRiccatiResidual) +
                " (ill-conditioned controller.q_* / controller.r or nominal parameters)");
  }
  reset();
}

void LqrController::reset() { last_.assign(channel_names().size(), 0.0); }

double LqrController::update(const SensedState& sensed) {
  const Eigen::Vector4d s(sensed.x, sensed.x_dot, sensed.theta, sensed.theta_dot);
  if (!s.allFinite()) {
    throw ControllerFault("lqr at t = " + format_real(sensed.t) + " s: sensed state is not finite (x " +
                          format_real(s[0]) + ", x_dot " + format_real(s[1]) + ", theta " +
                          format_real(s[2]) + ", theta_dot " + format_real(s[3]) + ")");
  }
  double force = 0.0;
  for (int i = 0; i < 4; ++i) {
    last_[static_cast<std::size_t>(i)] = -gain_[i] * s[i];
    force += last_[static_cast<std::size_t>(i)];
  }
  last_[4] = force;
  return force;
}

const std::vector<std::string>& LqrController::channel_names() const {
  static const std::vector<std::string> names = {"force_x", "force_x_dot", "force_theta",
                                                 "force_theta_dot", "force"};
  return names;
}

std::vector<double> LqrController::channel_values() const { return last_; }

std::optional<ControllerSnapshot> LqrController::snapshot() const { return ControllerSnapshot{type(), last_}; }

void LqrController::restore(const ControllerSnapshot& snapshot) {
  check_snapshot_shape(snapshot, type(), last_.size());
  last_ = snapshot.values;
}

Eigen::Vector4cd LqrController::closed_loop_eigenvalues() const {
  const Eigen::Matrix4d closed = config_.design == LqrDesign::continuous
                                     ? Eigen::Matrix4d(linear_.A - linear_.B * gain_)
                                     : Eigen::Matrix4d(Ad_ - Bd_ * gain_);
  return Eigen::EigenSolver<Eigen::Matrix4d>(closed).eigenvalues();
}

ControllerType lqr_controller_type() {
  return table_controller_type<LqrConfig, LqrController>(
      "lqr", "LQR full-state feedback on the cart-pole linearized about upright", lqr_config_fields(), {},
      &LqrConfig::nominal);
}

}  // namespace cartpole
