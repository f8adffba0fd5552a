#include "controllers/pct_rbfn/pct_rbfn_controller.h"

#include "cartpole/controllers/table_controller_type.h"

#include <algorithm>
#include <cmath>

namespace cartpole {
namespace {

const PctRbfnConfig& validated(const PctRbfnConfig& config) {
  config.validate();
  return config;
}

Eigen::MatrixXd centre_matrix(const PctRbfnConfig& config) {
  Eigen::MatrixXd centres(config.rbf_nodes, static_cast<Eigen::Index>(config.rbf_inputs.size()));
  for (int j = 0; j < config.rbf_nodes; ++j) {
    for (std::size_t i = 0; i < config.rbf_inputs.size(); ++i) {
      centres(j, static_cast<Eigen::Index>(i)) = config.rbf_centres[static_cast<std::size_t>(j)][i];
    }
  }
  return centres;
}

std::string number(double value) { return format_real(value); }

}  // namespace

PctRbfnController::PctRbfnController(const PctRbfnConfig& config)
    : config_(validated(config)),
      network_(centre_matrix(config_), config_.rbf_width),
      outer_filter_gain_(-std::expm1(-config_.dt / config_.outer_filter_time_constant)) {
  reset();
}

void PctRbfnController::reset() {
  zeta1_ = 0.0;
  p_hat_ = Eigen::VectorXd::Constant(network_.node_count(), config_.initial_p_weight);
  t_hat_ = Eigen::VectorXd::Constant(network_.node_count(), config_.initial_t_weight);
  eta_hat_ = config_.initial_eta_hat;
  theta_ref_ = 0.0;
  theta_ref_started_ = false;
  last_ = PctRbfnSignals{};
}

double PctRbfnController::robust_term(double sigma3) const {
  switch (config_.robust_term) {
    case RobustTerm::tanh: return eta_hat_ * std::tanh(sigma3 / config_.epsilon);
    case RobustTerm::sign: return eta_hat_ * static_cast<double>((sigma3 > 0.0) - (sigma3 < 0.0));
    case RobustTerm::sat: return eta_hat_ * std::clamp(sigma3 / config_.epsilon, -1.0, 1.0);
    case RobustTerm::paper_printed: return std::abs(sigma3) * eta_hat_;  // (26) as printed
  }
  return 0.0;
}

double PctRbfnController::eta_hat_rate(double sigma3) const {
  // (23): the proof needs r3 |sigma3|; the printed law r3 sigma3 goes with the printed (26).
  double rate = config_.robust_term == RobustTerm::paper_printed ? config_.r3 * sigma3
                                                                 : config_.r3 * std::abs(sigma3);
  // Dead zone (Peterson & Narendra 1982; Ioannou & Sun 1996, sec. 8.5.4): noise keeps |sigma3|
  // above zero, and r3 |sigma3| integrates it without bound; below the floor, do not adapt.
  if (config_.eta_dead_zone > 0.0 && std::abs(sigma3) <= config_.eta_dead_zone) rate = 0.0;
  // sigma-modification (Ioannou & Kokotovic 1983; Ioannou & Sun 1996, sec. 8.5.2): a leak that
  // bounds eta_hat whatever sigma3 does, at the cost of a small bias.
  if (config_.eta_leakage > 0.0) rate -= config_.eta_leakage * eta_hat_;
  return rate;
}

void PctRbfnController::fault(const SensedState& sensed, const std::string& what) const {
  throw ControllerFault("pct_rbfn at t = " + number(sensed.t) + " s: " + what);
}

double PctRbfnController::update(const SensedState& sensed) {
  if (!std::isfinite(sensed.theta)) fault(sensed, "sensed theta is not finite (" + number(sensed.theta) + ")");
  if (!std::isfinite(sensed.theta_dot)) {
    fault(sensed, "sensed theta_dot is not finite (" + number(sensed.theta_dot) + ")");
  }
  const PctRbfnConfig& c = config_;
  PctRbfnSignals s;

  // Errors (9). The paper's references are zero; the outer loop sets the angle reference theta_d,
  // a low-pass of its command, whose derivative the filter gives exactly (no differentiation of
  // noisy sensed signals).
  if (c.outer_loop) {
    const double command = outer_loop_command(sensed);
    if (!theta_ref_started_) {
      theta_ref_ = command;
      theta_ref_started_ = true;
    }
    s.theta_ref = theta_ref_;
    s.theta_ref_dot = (command - theta_ref_) / c.outer_filter_time_constant;
    // Exact discretization of tau dr/dt = command - r over one control period.
    theta_ref_ += (command - theta_ref_) * outer_filter_gain_;
  }
  const double nu1 = zeta1_;
  const double nu2 = sensed.theta - s.theta_ref;
  const double nu3 = sensed.theta_dot - s.theta_ref_dot;
  // Cascade (10), (13), (16).
  s.zeta1 = zeta1_;
  s.sigma1 = nu1;
  s.sigma2 = c.k1 * s.sigma1 + nu2;
  s.sigma3 = nu3 + c.k1 * nu2 + c.k2 * s.sigma2;

  // RBFN (1) on the selected errors.
  Eigen::VectorXd& z = rbf_input_;
  z.resize(static_cast<Eigen::Index>(c.rbf_inputs.size()));
  for (std::size_t i = 0; i < c.rbf_inputs.size(); ++i) {
    const RbfInput input = c.rbf_inputs[i];
    z[static_cast<Eigen::Index>(i)] = input == RbfInput::zeta1 ? nu1 : input == RbfInput::theta ? nu2 : nu3;
  }
  network_.activations(z, activations_);
  const Eigen::VectorXd& h = activations_;
  s.f_hat = p_hat_.dot(h);
  s.g_hat = t_hat_.dot(h);
  s.eta_hat = eta_hat_;
  s.P_norm = p_hat_.norm();
  s.T_norm = t_hat_.norm();
  s.u_r = robust_term(s.sigma3);

  // Control (29) with the divisor clamp max(g_hat, ghat_min).
  if (c.ghat_clamp) {
    s.clamp_active = s.g_hat < c.ghat_min ? 1.0 : 0.0;
    s.divisor = std::max(s.g_hat, c.ghat_min);
  } else {
    s.divisor = s.g_hat;
    if (!(s.divisor > 0.0)) {
      fault(sensed, "g_hat = " + number(s.g_hat) +
                        " <= 0 with controller.ghat_clamp off: (29) would divide by an estimate of g "
                        "with the wrong sign (g > 0), and the loop diverges. This is the paper's "
                        "erratum; enable controller.ghat_clamp and controller.ghat_projection");
    }
  }
  s.u = (-s.f_hat - c.k3 * s.sigma3 - (c.k1 + c.k2) * nu3 - c.k1 * c.k2 * nu2 - s.u_r) / s.divisor;
  if (!std::isfinite(s.u)) {
    fault(sensed, "control (29) is not finite (u = " + number(s.u) + ", f_hat = " + number(s.f_hat) +
                      ", divisor = " + number(s.divisor) + ", sigma3 = " + number(s.sigma3) + ")");
  }
  s.force = -s.u;  // the paper's u is -F (controller.md, sign convention)
  if (c.friction_compensation > 0.0) {
    // The cart's Coulomb friction opposes x_dot; (29) knows nothing of the cart, so cancel it here.
    if (!std::isfinite(sensed.x_dot)) fault(sensed, "friction compensation: sensed x_dot is not finite (" + number(sensed.x_dot) + ")");
    s.force += c.friction_compensation * std::tanh(sensed.x_dot / c.friction_velocity);
  }

  // Adaptive laws (23), forward Euler at the control period; with weight_leakage, each weight
  // also decays toward its initial value (sigma-modification, Ioannou & Kokotovic 1983).
  p_hat_ += (c.dt * c.r1 * s.sigma3) * h;
  Eigen::VectorXd& delta_t_hat = delta_t_hat_;
  delta_t_hat = (c.dt * c.r2 * s.sigma3 * s.u) * h;
  if (c.weight_leakage > 0.0) {
    p_hat_ -= (c.dt * c.weight_leakage) * (p_hat_ - Eigen::VectorXd::Constant(p_hat_.size(), c.initial_p_weight));
    delta_t_hat -= (c.dt * c.weight_leakage) * (t_hat_ - Eigen::VectorXd::Constant(t_hat_.size(), c.initial_t_weight));
  }
  if (c.ghat_projection) {
    // Discrete projection: never let this update take g_hat (at the current z) below ghat_min.
    const double delta_g_hat = delta_t_hat.dot(h);
    if (delta_g_hat < 0.0 && s.g_hat + delta_g_hat < c.ghat_min) {
      delta_t_hat *= std::max(0.0, s.g_hat - c.ghat_min) / -delta_g_hat;
      s.projection_active = 1.0;
    }
  }
  t_hat_ += delta_t_hat;
  eta_hat_ += c.dt * eta_hat_rate(s.sigma3);
  // Projection onto [0, eta_max] (Ioannou & Sun 1996, sec. 8.5.5): a hard bound on the gain.
  if (eta_hat_ > c.eta_max) eta_hat_ = c.eta_max;
  if (c.eta_leakage > 0.0 && eta_hat_ < 0.0) eta_hat_ = 0.0;  // the leak never makes the gain negative
  zeta1_ += c.dt * nu2;  // zeta1 = integral of the angle error, the controller's own virtual state

  last_ = s;
  return s.force;
}

double PctRbfnController::outer_loop_command(const SensedState& sensed) const {
  const PctRbfnConfig& c = config_;
  if (!std::isfinite(sensed.x) || !std::isfinite(sensed.x_dot)) {
    fault(sensed, "outer loop: sensed x or x_dot is not finite (" + number(sensed.x) + ", " + number(sensed.x_dot) + ")");
  }
  return std::clamp(-(c.outer_kx * sensed.x + c.outer_kv * sensed.x_dot), -c.outer_theta_limit, c.outer_theta_limit);
}

const std::vector<std::string>& PctRbfnController::channel_names() const {
  static const std::vector<std::string> names = {
      "zeta1", "sigma1", "sigma2", "sigma3", "f_hat", "g_hat", "divisor", "u_r", "eta_hat", "u",
      "force", "clamp_active", "projection_active", "P_norm", "T_norm"};
  // The outer loop's reference is a channel only when there is an outer loop, so the paper's
  // telemetry keeps its columns.
  static const std::vector<std::string> with_outer_loop = [] {
    std::vector<std::string> all = names;
    all.push_back("theta_ref");
    all.push_back("theta_ref_dot");
    return all;
  }();
  return config_.outer_loop ? with_outer_loop : names;
}

std::vector<double> PctRbfnController::channel_values() const {
  std::vector<double> values;
  write_channel_values(values);
  return values;
}

void PctRbfnController::write_channel_values(std::vector<double>& out) const {
  const PctRbfnSignals& s = last_;
  const double values[] = {s.zeta1, s.sigma1, s.sigma2, s.sigma3, s.f_hat, s.g_hat, s.divisor, s.u_r, s.eta_hat,
                           s.u, s.force, s.clamp_active, s.projection_active, s.P_norm, s.T_norm,
                           s.theta_ref, s.theta_ref_dot};
  // The last two (the outer loop's reference) are channels only with the outer loop.
  out.assign(std::begin(values), std::end(values) - (config_.outer_loop ? 0 : 2));
}

namespace {
// The signals of the last update, in a fixed order, for snapshots.
constexpr double PctRbfnSignals::*kSignalFields[] = {
    &PctRbfnSignals::zeta1,     &PctRbfnSignals::sigma1,        &PctRbfnSignals::sigma2,
    &PctRbfnSignals::sigma3,    &PctRbfnSignals::f_hat,         &PctRbfnSignals::g_hat,
    &PctRbfnSignals::divisor,   &PctRbfnSignals::u_r,           &PctRbfnSignals::eta_hat,
    &PctRbfnSignals::u,         &PctRbfnSignals::force,         &PctRbfnSignals::clamp_active,
    &PctRbfnSignals::projection_active, &PctRbfnSignals::P_norm, &PctRbfnSignals::T_norm,
    &PctRbfnSignals::theta_ref, &PctRbfnSignals::theta_ref_dot};
constexpr size_t kScalarStates = 4;  // zeta1, eta_hat, theta_ref, theta_ref_started
}  // namespace

std::optional<ControllerSnapshot> PctRbfnController::snapshot() const {
  ControllerSnapshot snapshot{type(), {zeta1_, eta_hat_, theta_ref_, theta_ref_started_ ? 1.0 : 0.0}};
  std::vector<double>& v = snapshot.values;
  v.insert(v.end(), p_hat_.data(), p_hat_.data() + p_hat_.size());
  v.insert(v.end(), t_hat_.data(), t_hat_.data() + t_hat_.size());
  for (const auto field : kSignalFields) v.push_back(last_.*field);
  return snapshot;
}

void PctRbfnController::restore(const ControllerSnapshot& snapshot) {
  const auto nodes = static_cast<size_t>(network_.node_count());
  check_snapshot_shape(snapshot, type(), kScalarStates + 2 * nodes + std::size(kSignalFields));
  const std::vector<double>& v = snapshot.values;
  zeta1_ = v[0];
  eta_hat_ = v[1];
  theta_ref_ = v[2];
  theta_ref_started_ = v[3] != 0.0;
  const double* next = v.data() + kScalarStates;
  p_hat_ = Eigen::Map<const Eigen::VectorXd>(next, static_cast<Eigen::Index>(nodes));
  t_hat_ = Eigen::Map<const Eigen::VectorXd>(next + nodes, static_cast<Eigen::Index>(nodes));
  next += 2 * nodes;
  for (const auto field : kSignalFields) last_.*field = *next++;
}

ControllerType pct_rbfn_controller_type() {
  return table_controller_type<PctRbfnConfig, PctRbfnController>(
      "pct_rbfn", "PCT-RBFN adaptive cascade of Rahmani et al. (2021), corrected (docs/controller.md)",
      pct_rbfn_config_fields(),
      {{"canonical", PctRbfnConfig{}}, {"paper_literal", PctRbfnConfig::paper_literal()}});
}

}  // namespace cartpole
