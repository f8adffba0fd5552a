#include "src/identify/identification_outputs.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/identify/identification_report.h"
#include "src/io/atomic_file.h"

namespace cartpole::identify {
namespace {

// The 95 % interval's half width over the standard error (normal: the residuals number thousands).
constexpr double kZ95 = 1.959963984540054;

std::string n(double v) { return format_audit_number(v); }

const char* role_text(ParameterResult::Role role) {
  switch (role) {
    case ParameterResult::Role::fitted: return "fitted";
    case ParameterResult::Role::fixed: return "fixed";
    case ParameterResult::Role::model: return "model";
  }
  return "model";
}

bool measured(const ParameterResult& p) { return p.role == ParameterResult::Role::fitted && p.identifiable; }

std::string vector_text(const Eigen::Vector3d& v) {
  std::string text = "[";
  for (int i = 0; i < 3; ++i) text.append(i ? ", " : "").append(format_double(v[i]));
  return text.append("]");
}

}  // namespace

std::string identified_yaml(const IdentificationResult& r) {
  std::ostringstream out;
  out << "# cartpole identify: model " << r.model_path << "\n";
  for (const ExperimentResult& e : r.experiments) out << "#   log " << e.source << " (" << e.samples << " samples)\n";
  out << "# Fitted values with 95 % intervals (covariance from the Jacobian at the optimum, fit.json):\n";
  for (const ParameterResult& p : r.parameters) {
    const ParameterInfo& pi = info(p.key);
    if (p.role == ParameterResult::Role::fitted && !p.identifiable) {
      out << "#   " << pi.name << ": NOT identifiable from these logs (not written below; --fix it)\n";
    } else if (measured(p)) {
      out << "#   " << pi.name << " = " << n(p.value) << " ± " << n(kZ95 * p.standard_error) << " " << pi.unit << "\n";
    } else if (p.role == ParameterResult::Role::fixed) {
      out << "#   " << pi.name << " = " << n(p.value) << " " << pi.unit << " (fixed with --fix, not measured)\n";
    }
  }
  for (const CombinationResult& c : r.combinations) {
    if (c.involves_fitted && c.determined) out << "#   " << c.name << " = " << n(c.value) << " ± " << n(kZ95 * c.standard_error) << " " << c.unit << "\n";
  }
  out << "#   input delay: " << r.delay_steps << " physics steps" << (r.delay_searched ? " (searched)" : r.delay_fixed ? " (fixed)" : " (assumed)") << "\n";
  if (r.parameter(ParameterKey::actuator_gain).role != ParameterResult::Role::model ||
      r.parameter(ParameterKey::sensor_theta_offset).role != ParameterResult::Role::model) {
    out << "# actuator.gain and sensor.theta_offset belong to the rig, not the URDF: they are not model_overrides.\n";
  }
  for (const std::string& note : r.notes) out << "# Note: " << note << "\n";
  // The overrides: what was measured, and what the user fixed (which the measured values assume).
  std::vector<ParameterKey> keys;
  for (const ParameterResult& p : r.parameters) {
    if ((measured(p) || p.role == ParameterResult::Role::fixed) && p.key != ParameterKey::actuator_gain &&
        p.key != ParameterKey::sensor_theta_offset) {
      keys.push_back(p.key);
    }
  }
  ParameterValues values{};
  for (const ParameterResult& p : r.parameters) at(values, p.key) = p.value;
  const ModelOverrides o = overrides_for(r.model, values, keys);
  out << "model_overrides:\n";
  if (o.empty()) {
    out << "  {}\n";
    return out.str();
  }
  if (!o.links.empty()) {
    out << "  links:\n";
    for (const LinkOverride& l : o.links) {
      out << "    " << l.link << ":\n";
      if (l.mass) out << "      mass: " << format_double(*l.mass) << "\n";
      if (l.com) out << "      com: " << vector_text(*l.com) << "\n";
      if (!l.inertia.empty()) {
        out << "      inertia: {";
        for (size_t i = 0; i < l.inertia.size(); ++i) out << (i ? ", " : "") << l.inertia[i].name << ": " << format_double(l.inertia[i].value);
        out << "}\n";
      }
    }
  }
  if (!o.joints.empty()) {
    out << "  joints:\n";
    for (const JointOverride& j : o.joints) {
      out << "    " << j.joint << ":\n";
      if (j.damping) out << "      damping: " << format_double(*j.damping) << "\n";
      if (j.friction) out << "      friction: " << format_double(*j.friction) << "\n";
    }
  }
  return out.str();
}

nlohmann::ordered_json fit_json(const IdentificationResult& r) {
  using json = nlohmann::ordered_json;
  json j;
  j["model"] = r.model_path;
  j["method"] = "multiple shooting, Ceres Levenberg-Marquardt, automatic derivatives (ceres::Jet) of the closed-form plant "
                "(RK4 with joint damping and friction), Coulomb friction smoothed as tanh(v / " + format_double(kCartFrictionSmoothing) +
                "), then refined on joined segments with the smoothing sharpened (residuals.refined_segment_seconds, "
                "friction_smoothing)";
  json params = json::array();
  for (const ParameterResult& p : r.parameters) {
    const ParameterInfo& pi = info(p.key);
    json e{{"key", pi.name}, {"unit", pi.unit}, {"role", role_text(p.role)}, {"model_value", p.model_value}};
    if (p.role == ParameterResult::Role::fitted) {
      e["identifiable"] = p.identifiable;
      if (p.identifiable) {
        e["value"] = p.value;
        e["standard_error"] = p.standard_error;
        e["interval_95"] = {p.value - kZ95 * p.standard_error, p.value + kZ95 * p.standard_error};
      } else {
        e["value"] = nullptr;  // not measured: the optimizer's point on a line the data cannot see
        e["optimizer_value"] = p.value;
        e["unseen_variance_ratio"] = p.unseen_variance_ratio;
      }
    } else {
      e["value"] = p.value;
    }
    params.push_back(e);
  }
  j["parameters"] = params;
  json fitted = json::array();
  for (ParameterKey k : r.fitted) fitted.push_back(info(k).name);
  j["fitted"] = fitted;
  json correlation = json::array(), covariance = json::array();
  for (Eigen::Index a = 0; a < r.covariance.rows(); ++a) {
    json crow = json::array(), vrow = json::array();
    for (Eigen::Index b = 0; b < r.covariance.cols(); ++b) {
      const double denominator = std::sqrt(r.covariance(a, a) * r.covariance(b, b));
      const bool both = r.parameter(r.fitted[static_cast<size_t>(a)]).identifiable && r.parameter(r.fitted[static_cast<size_t>(b)]).identifiable;
      crow.push_back(both && denominator > 0.0 ? json(r.covariance(a, b) / denominator) : json(nullptr));
      vrow.push_back(both ? json(r.covariance(a, b)) : json(nullptr));
    }
    correlation.push_back(crow);
    covariance.push_back(vrow);
  }
  j["covariance"] = covariance;
  j["correlation"] = correlation;
  json sv = json::array();
  for (Eigen::Index i = 0; i < r.singular_values.size(); ++i) sv.push_back(r.singular_values[i]);
  j["scaled_jacobian_singular_values"] = sv;
  json combos = json::array();
  for (const CombinationResult& c : r.combinations) {
    if (!c.involves_fitted) continue;
    json e{{"name", c.name}, {"unit", c.unit}, {"determined", c.determined}, {"value", c.value}};
    if (c.determined) {
      e["standard_error"] = c.standard_error;
      e["interval_95"] = {c.value - kZ95 * c.standard_error, c.value + kZ95 * c.standard_error};
    }
    combos.push_back(e);
  }
  j["combinations"] = combos;
  json delay{{"steps", r.delay_steps}, {"physics_step", r.physics_step}, {"seconds", r.delay_steps * r.physics_step},
             {"searched", r.delay_searched}, {"fixed", r.delay_fixed}};
  json trials = json::array();
  for (const DelayTrial& t : r.delay_trials) trials.push_back({{"steps", t.steps}, {"rms_x", t.sigma_x}, {"rms_theta", t.sigma_theta}, {"log_likelihood", t.log_likelihood},
                                                     {"iterations", t.iterations}});
  delay["trials"] = trials;
  j["delay"] = delay;
  j["friction_smoothing"] = {{"cart", r.cart_smoothing}, {"pole", r.pole_smoothing}};
  j["residuals"] = {{"count", r.residuals},
                    {"segments", r.segments},
                    {"segment_seconds", r.segment_seconds},
                    {"refined_segment_seconds", r.refined_segment_seconds},
                    {"robust_loss", r.loss},
                    {"weighted_variance", r.residual_variance},
                    {"rms_x_smoothed_friction", r.sigma_x},
                    {"rms_theta_smoothed_friction", r.sigma_theta},
                    {"rms_x_exact_friction", r.exact_sigma_x},
                    {"rms_theta_exact_friction", r.exact_sigma_theta}};
  j["solver"] = {{"iterations", r.iterations},
                 {"seconds", r.solver_seconds},
                 {"cpu_seconds", r.solver_cpu_seconds},
                 {"seconds_per_iteration", r.iterations > 0 ? r.solver_seconds / r.iterations : 0.0},
                 {"termination", r.termination}};
  json experiments = json::array();
  for (const ExperimentResult& e : r.experiments) {
    const auto replay = [](const ReplayError& x) {
      return json{{"rms_x", x.rms_x}, {"rms_theta", x.rms_theta}, {"windows", x.windows}, {"horizon", x.horizon}};
    };
    experiments.push_back({{"source", e.source}, {"samples", e.samples}, {"sample_interval", e.sample_interval},
                           {"substeps", e.substeps}, {"gravity", e.gravity},
                           {"bullet_replay_fitted", replay(e.replay_fitted)}, {"bullet_replay_given_model", replay(e.replay_given)}});
  }
  j["experiments"] = experiments;
  if (!r.holdouts.empty()) j["holdout"] = holdout_json(r.holdouts);
  j["notes"] = r.notes;
  return j;
}

void print_summary(const IdentificationResult& r, std::ostream& out) {
  out << "Identified from " << r.experiments.size() << " experiment(s), " << r.segments << " segments, " << r.residuals
      << " residuals; " << r.iterations << " Ceres iterations in " << n(r.solver_seconds) << " s, "
      << n(r.iterations > 0 ? 1e3 * r.solver_seconds / r.iterations : 0.0) << " ms each (" << r.termination << ")\n";
  for (const ParameterResult& p : r.parameters) {
    const ParameterInfo& pi = info(p.key);
    if (p.role == ParameterResult::Role::model) continue;
    out << "  " << pi.name << ": ";
    if (p.role == ParameterResult::Role::fixed) {
      out << n(p.value) << " " << pi.unit << " (fixed)\n";
    } else if (!p.identifiable) {
      out << "NOT identifiable\n";
    } else {
      out << n(p.value) << " ± " << n(kZ95 * p.standard_error) << " " << pi.unit << " (95 %; model " << n(p.model_value) << ")\n";
    }
  }
  for (const CombinationResult& c : r.combinations) {
    if (c.involves_fitted && c.determined) out << "  " << c.name << ": " << n(c.value) << " ± " << n(kZ95 * c.standard_error) << " " << c.unit << "\n";
  }
  out << "  input delay: " << r.delay_steps << " steps (" << n(r.delay_steps * r.physics_step) << " s)"
      << (r.delay_searched ? ", searched" : "") << "\n";
  out << "  residual RMS: x " << n(r.sigma_x) << " m, theta " << n(r.sigma_theta) << " rad; with exact Coulomb friction x "
      << n(r.exact_sigma_x) << " m, theta " << n(r.exact_sigma_theta) << " rad\n";
  for (const ExperimentResult& e : r.experiments) {
    out << "  Bullet replay of " << e.source << " (" << e.replay_fitted.windows << " windows of " << n(e.replay_fitted.horizon)
        << " s): RMS theta " << n(e.replay_fitted.rms_theta) << " rad, x " << n(e.replay_fitted.rms_x)
        << " m (the model as given: theta " << n(e.replay_given.rms_theta) << " rad, x " << n(e.replay_given.rms_x) << " m)\n";
  }
  print_holdout(r.holdouts, out);
  for (const std::string& note : r.notes) out << "  note: " << note << "\n";
}

void write_identification(const IdentificationResult& result, const std::string& directory) {
  namespace fs = std::filesystem;
  if (fs::exists(directory) && !fs::is_directory(directory)) throw Error(directory + ": cannot create the output directory: it is a file");
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw Error(directory + ": cannot create the output directory: " + ec.message());
  write_file_atomically((fs::path(directory) / "fit.json").string(), fit_json(result).dump(2) + "\n");
  write_file_atomically((fs::path(directory) / "identified.yaml").string(), identified_yaml(result));
  write_file_atomically((fs::path(directory) / "report.html").string(), identification_report_html(result));
}

}  // namespace cartpole::identify
