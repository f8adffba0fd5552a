#include "controllers/pct_rbfn/pct_rbfn_config.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace cartpole {
namespace {

constexpr RobustTerm kRobustTerms[] = {RobustTerm::tanh, RobustTerm::sign, RobustTerm::sat,
                                       RobustTerm::paper_printed};
constexpr RbfInput kRbfInputs[] = {RbfInput::zeta1, RbfInput::theta, RbfInput::theta_dot};

// The unit of a centre coordinate along each RBF input.
std::string rbf_input_unit(RbfInput input) {
  switch (input) {
    case RbfInput::zeta1: return "rad s";
    case RbfInput::theta: return "rad";
    case RbfInput::theta_dot: return "rad/s";
  }
  return "";
}

}  // namespace

std::string to_string(RobustTerm term) {
  switch (term) {
    case RobustTerm::tanh: return "tanh";
    case RobustTerm::sign: return "sign";
    case RobustTerm::sat: return "sat";
    case RobustTerm::paper_printed: return "paper_printed";
  }
  return "?";
}

RobustTerm robust_term_from_string(std::string_view field, std::string_view name) {
  for (RobustTerm term : kRobustTerms) {
    if (to_string(term) == name) return term;
  }
  throw_field_error(field, "expected one of tanh, sign, sat, paper_printed, got '" +
                               std::string(name) + "'");
}

std::string to_string(RbfInput input) {
  switch (input) {
    case RbfInput::zeta1: return "zeta1";
    case RbfInput::theta: return "theta";
    case RbfInput::theta_dot: return "theta_dot";
  }
  return "?";
}

RbfInput rbf_input_from_string(std::string_view field, std::string_view name) {
  for (RbfInput input : kRbfInputs) {
    if (to_string(input) == name) return input;
  }
  throw_field_error(field, "expected RBF inputs among zeta1, theta, theta_dot, got '" +
                               std::string(name) + "'");
}

std::vector<std::vector<double>> diagonal_centres(int n, int inputs, double lo, double hi) {
  std::vector<std::vector<double>> centres;
  for (int j = 0; j < n; ++j) {
    const double c = n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * j / (n - 1);
    centres.emplace_back(static_cast<std::size_t>(inputs), c);
  }
  return centres;
}

PctRbfnConfig PctRbfnConfig::paper_literal() {
  PctRbfnConfig config;
  config.robust_term = RobustTerm::paper_printed;
  config.ghat_clamp = false;
  config.ghat_projection = false;
  return config;
}

void PctRbfnConfig::validate() const {
  require_positive("dt", dt, "s");
  // Adaptation rates and cascade gains: the passivity argument of Section 3 needs them > 0.
  require_positive("r1", r1, "1");
  require_positive("r2", r2, "1");
  require_positive("r3", r3, "1");
  require_positive("k1", k1, "1/s");
  require_positive("k2", k2, "1/s");
  require_positive("k3", k3, "1/s");

  if (rbf_inputs.empty()) throw_field_error("rbf_inputs", "must name at least one input (got none)");
  for (std::size_t i = 0; i < rbf_inputs.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (rbf_inputs[i] == rbf_inputs[k]) {
        throw_field_error("rbf_inputs", "lists '" + to_string(rbf_inputs[i]) + "' twice");
      }
    }
  }
  if (rbf_nodes < 1) {
    throw_field_error("rbf_nodes", "must be >= 1 (got " + std::to_string(rbf_nodes) + ")");
  }
  if (rbf_centres.size() != static_cast<std::size_t>(rbf_nodes)) {
    throw_field_error("rbf_centres", "expected rbf_nodes = " + std::to_string(rbf_nodes) +
                                         " rows, got " + std::to_string(rbf_centres.size()));
  }
  for (std::size_t j = 0; j < rbf_centres.size(); ++j) {
    if (rbf_centres[j].size() != rbf_inputs.size()) {
      throw_field_error("rbf_centres",
                        "row " + std::to_string(j) + " has " + std::to_string(rbf_centres[j].size()) +
                            " entries, expected one per RBF input (" +
                            std::to_string(rbf_inputs.size()) + ")");
    }
    for (std::size_t i = 0; i < rbf_centres[j].size(); ++i) {
      if (!std::isfinite(rbf_centres[j][i])) {
        throw_field_error("rbf_centres", "row " + std::to_string(j) + " entry " + std::to_string(i) +
                                             " must be finite [" + rbf_input_unit(rbf_inputs[i]) +
                                             "] (got " + format_real(rbf_centres[j][i]) + ")");
      }
    }
  }
  require_positive("rbf_width", rbf_width, "same units as the RBF inputs");

  require_finite("initial_p_weight", initial_p_weight, "rad/s^2");
  require_finite("initial_t_weight", initial_t_weight, "N^-1 rad/s^2");
  // With the guards on, g_hat(0) = initial_t_weight * sum_j h_j(z) must have the sign of the
  // true g > 0 (controller.md); without them the controller reports a wrong-sign divisor itself.
  if ((ghat_clamp || ghat_projection) && !(initial_t_weight > 0.0)) {
    throw_field_error("initial_t_weight",
                      "must be > 0 so that g_hat(0) has the sign of g (got " +
                          format_real(initial_t_weight) + ")");
  }
  require_non_negative("initial_eta_hat", initial_eta_hat, "rad/s^2");
  require_positive("epsilon", epsilon, "rad/s");
  require_positive("ghat_min", ghat_min, "N^-1 rad/s^2");
  require_non_negative("outer_kx", outer_kx, "rad/m");
  require_non_negative("outer_kv", outer_kv, "rad s/m");
  require_positive("outer_filter_time_constant", outer_filter_time_constant, "s");
  require_positive("outer_theta_limit", outer_theta_limit, "rad");
  require_non_negative("eta_dead_zone", eta_dead_zone, "rad/s");
  require_non_negative("eta_leakage", eta_leakage, "1/s");
  if (!(eta_max > 0.0)) throw_field_error("eta_max", "must be > 0 [rad/s^2] (inf: no bound) (got " + format_real(eta_max) + ")");
  if (initial_eta_hat > eta_max) {
    throw_field_error("initial_eta_hat", "must not exceed eta_max (got " + format_real(initial_eta_hat) + " > " +
                                             format_real(eta_max) + ")");
  }
  require_non_negative("weight_leakage", weight_leakage, "1/s");
  require_non_negative("friction_compensation", friction_compensation, "N");
  require_positive("friction_velocity", friction_velocity, "m/s");
  // A setting the chosen law never reads is a mistake (the run would silently ignore it). Only a
  // value other than the default counts: a resolved scenario lists every field, defaults included.
  const PctRbfnConfig defaults;
  if ((robust_term == RobustTerm::sign || robust_term == RobustTerm::paper_printed) && epsilon != defaults.epsilon) {
    throw_field_error("epsilon", "applies only to robust_term tanh or sat, and robust_term is " +
                                     to_string(robust_term) + " (got " + format_real(epsilon) + ")");
  }
  if (!outer_loop) {
    const std::pair<const char*, double> outer[] = {
        {"outer_kx", outer_kx - defaults.outer_kx},
        {"outer_kv", outer_kv - defaults.outer_kv},
        {"outer_filter_time_constant", outer_filter_time_constant - defaults.outer_filter_time_constant},
        {"outer_theta_limit", outer_theta_limit - defaults.outer_theta_limit}};
    for (const auto& [field, change] : outer) {
      if (change != 0.0) throw_field_error(field, "applies only with outer_loop: true, and the outer loop is off");
    }
  }
  if (friction_compensation == 0.0 && friction_velocity != defaults.friction_velocity) {
    throw_field_error("friction_velocity", "applies only with friction_compensation > 0, and it is 0");
  }
}

namespace {
// Three significant digits: the derived quantities of a stability message (0.667 m, not 0.6666666666666667).
std::string three_digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}
}  // namespace

void PctRbfnConfig::validate_on_plant(const NominalCartPole& plant) const {
  if (!outer_loop) return;
  const double m = plant.pole_mass, l = plant.pole_com_distance;
  if (!(m > 0.0 && l > 0.0)) return;  // no pendulum to lean: nothing the outer loop's design assumes
  // The pole's non-minimum-phase lever: J_pivot / (m·l), 0.667 m on Table 1.
  const double lever = (plant.pole_inertia_com + m * l * l) / (m * l);
  const std::string on_plant = " with L = J_pivot/(m l) = " + three_digits(lever) +
                               " m of the plant, the outer loop is unstable (docs/controller-extensions.md: "
                               "characteristic polynomial (tau_f - L k_v) s^3 + (1 - L k_x) s^2 + g k_v s + g k_x)";
  if (!(lever * outer_kx < 1.0)) {
    throw_field_error("outer_kx", "L * outer_kx = " + three_digits(lever * outer_kx) + " must be < 1:" + on_plant +
                                      " (got outer_kx " + format_real(outer_kx) + " rad/m; < " +
                                      three_digits(1.0 / lever) + " needed)");
  }
  if (!(outer_filter_time_constant > lever * outer_kv)) {
    throw_field_error("outer_filter_time_constant",
                      "must exceed L * outer_kv = " + three_digits(lever * outer_kv) + " s:" + on_plant + " (got " +
                          format_real(outer_filter_time_constant) + " s)");
  }
  if (outer_kx > 0.0 &&
      !((1.0 - lever * outer_kx) * outer_kv > (outer_filter_time_constant - lever * outer_kv) * outer_kx)) {
    throw_field_error("outer_filter_time_constant",
                      "(1 - L k_x) k_v = " + three_digits((1.0 - lever * outer_kx) * outer_kv) +
                          " must exceed (tau_f - L k_v) k_x = " +
                          three_digits((outer_filter_time_constant - lever * outer_kv) * outer_kx) +
                          " (Routh):" + on_plant + " (got outer_filter_time_constant " +
                          format_real(outer_filter_time_constant) + " s, outer_kv " + format_real(outer_kv) +
                          " rad s/m, outer_kx " + format_real(outer_kx) + " rad/m)");
  }
}

const std::vector<ConfigField<PctRbfnConfig>>& pct_rbfn_config_fields() {
  using C = PctRbfnConfig;
  static const std::vector<ConfigField<C>> fields = {
      real_field<C>("dt", "s", "control period; forward-Euler step of zeta1 and the adaptive laws", &C::dt),
      real_field<C>("r1", "1", "adaptation rate r1 of P_hat, eq. (23)", &C::r1),
      real_field<C>("r2", "1", "adaptation rate r2 of T_hat, eq. (23)", &C::r2),
      real_field<C>("r3", "1", "adaptation rate r3 of eta_hat, eq. (23) corrected", &C::r3),
      real_field<C>("k1", "1/s", "cascade gain k1, eq. (10)", &C::k1),
      real_field<C>("k2", "1/s", "cascade gain k2, eq. (13)", &C::k2),
      real_field<C>("k3", "1/s", "cascade gain k3, eqs. (16), (29)", &C::k3),
      {"rbf_inputs", "", "RBFN inputs z, comma-separated among zeta1, theta, theta_dot",
       [](C& c, std::string_view text) {
         c.rbf_inputs.clear();
         for (const std::string& name : parse_name_list_field("rbf_inputs", text)) {
           c.rbf_inputs.push_back(rbf_input_from_string("rbf_inputs", name));
         }
       },
       [](const C& c) {
         std::vector<std::string> names;
         for (RbfInput input : c.rbf_inputs) names.push_back(to_string(input));
         return format_name_list(names);
       }},
      {"rbf_nodes", "1", "number of RBFN nodes (rows of rbf_centres)",
       [](C& c, std::string_view text) {
         const std::int64_t n = parse_integer_field("rbf_nodes", text);
         if (n < 1 || n > std::numeric_limits<int>::max()) {
           throw_field_error("rbf_nodes", "must be a positive integer (got " + std::string(text) + ")");
         }
         c.rbf_nodes = static_cast<int>(n);
       },
       [](const C& c) { return std::to_string(c.rbf_nodes); }},
      {"rbf_centres", "units of the RBF inputs",
       "RBFN centres c_j, eq. (1): one row per node, one entry per input ('-1, -1; 0, 0; ...')",
       [](C& c, std::string_view text) { c.rbf_centres = parse_matrix_field("rbf_centres", text); },
       [](const C& c) { return format_matrix(c.rbf_centres); }},
      real_field<C>("rbf_width", "units of the RBF inputs", "Gaussian width b, eq. (1)", &C::rbf_width),
      real_field<C>("initial_p_weight", "rad/s^2", "P_hat_j(0) for every node", &C::initial_p_weight),
      real_field<C>("initial_t_weight", "N^-1 rad/s^2", "T_hat_j(0) for every node", &C::initial_t_weight),
      real_field<C>("initial_eta_hat", "rad/s^2", "eta_hat(0)", &C::initial_eta_hat),
      {"robust_term", "", "robust term u_r of eq. (26): tanh, sign, sat or paper_printed",
       [](C& c, std::string_view text) { c.robust_term = robust_term_from_string("robust_term", text); },
       [](const C& c) { return to_string(c.robust_term); }},
      real_field<C>("epsilon", "rad/s", "boundary layer of the tanh and sat robust terms", &C::epsilon),
      real_field<C>("ghat_min", "N^-1 rad/s^2", "lower bound of g used by the clamp and the projection",
                    &C::ghat_min),
      bool_field<C>("ghat_clamp", "divide by max(g_hat, ghat_min) in eq. (29)", &C::ghat_clamp),
      bool_field<C>("ghat_projection", "project each T_hat update so g_hat stays >= ghat_min",
                    &C::ghat_projection),
      bool_field<C>("outer_loop",
                    "cart regulation: track theta_d = low-pass of sat(-(outer_kx x + outer_kv x_dot))", &C::outer_loop),
      real_field<C>("outer_kx", "rad/m",
                    "outer loop: angle reference per metre of cart position (L * outer_kx must be < 1)", &C::outer_kx),
      real_field<C>("outer_kv", "rad s/m", "outer loop: angle reference per m/s of cart velocity", &C::outer_kv),
      real_field<C>("outer_filter_time_constant", "s",
                    "outer loop: time constant of the reference low-pass (must exceed L * outer_kv; "
                    "L = J_pivot/(m l) of the plant, checked at load)",
                    &C::outer_filter_time_constant),
      real_field<C>("outer_theta_limit", "rad", "outer loop: bound on |theta_d|", &C::outer_theta_limit),
      real_field<C>("eta_dead_zone", "rad/s", "no eta_hat adaptation while |sigma3| <= this (0: off)",
                    &C::eta_dead_zone),
      real_field<C>("eta_leakage", "1/s", "sigma-modification of eta_hat: d eta_hat/dt -= this * eta_hat (0: off)",
                    &C::eta_leakage),
      real_field<C>("eta_max", "rad/s^2", "projection of eta_hat onto [0, eta_max] (inf: off)", &C::eta_max),
      real_field<C>("weight_leakage", "1/s", "sigma-modification of P_hat, T_hat toward their initial values (0: off)",
                    &C::weight_leakage),
      real_field<C>("friction_compensation", "N",
                    "cart Coulomb friction feedforward: F += this * tanh(x_dot / friction_velocity) (0: off)",
                    &C::friction_compensation),
      real_field<C>("friction_velocity", "m/s", "velocity scale of the friction feedforward's smooth sign",
                    &C::friction_velocity),
  };
  return fields;
}

}  // namespace cartpole
