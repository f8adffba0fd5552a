#include "src/identify/holdout_check.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/identify/plant_prediction.h"
#include "src/identify/shooting_problem.h"
#include "src/run/saved_run.h"

namespace cartpole::identify {
namespace {

// The estimate's residual weights: only their ratio matters (x in m, θ in rad, alike on a rig).
constexpr double kSigma = 1e-3;
constexpr int kEstimateIterations = 50;

struct WindowStateCost {
  PlantPrediction* prediction;
  const ExperimentLog* log;
  size_t first, count;
  int delay_steps;
  double theta_offset;

  bool operator()(double const* const* parameters, double* residuals) const {
    const double* s = parameters[0];
    std::vector<double> x, theta;
    prediction->predict(*log, first, count, JointState{s[0], s[2], s[1], s[3]}, delay_steps, x, theta);
    for (size_t k = 0; k < count; ++k) {
      residuals[2 * k] = (x[k] - log->x[first + k]) / kSigma;
      residuals[2 * k + 1] = (theta[k] + theta_offset - log->theta[first + k]) / kSigma;
      if (!std::isfinite(residuals[2 * k]) || !std::isfinite(residuals[2 * k + 1])) return false;
    }
    return true;
  }
};

// The window's initial state that best explains its first `count` samples with this model.
void estimate_state(PlantPrediction& prediction, const ExperimentLog& log, Segment& window, size_t count, int delay_steps,
                    double theta_offset) {
  FLAGS_minloglevel = google::GLOG_FATAL;
  ceres::Problem problem;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<WindowStateCost, ceres::CENTRAL>(
      new WindowStateCost{&prediction, &log, window.first, count, delay_steps, theta_offset}, ceres::TAKE_OWNERSHIP);
  cost->AddParameterBlock(4);
  cost->SetNumResiduals(static_cast<int>(2 * count));
  problem.AddResidualBlock(cost, nullptr, window.state.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = kEstimateIterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  // A failed estimate keeps the measured start: the window's error then says so.
}

double ratio(double a, double b) { return b > 0.0 ? a / b : std::numeric_limits<double>::infinity(); }

nlohmann::ordered_json error_json(const ReplayError& e) {
  return {{"rms_x", e.rms_x}, {"rms_theta", e.rms_theta}, {"windows", e.windows}, {"horizon", e.horizon}};
}

}  // namespace

std::optional<HoldoutModel> true_model_of_run(const std::string& path, std::string& why) {
  if (!std::filesystem::is_directory(path)) {
    why = "a CSV log: its true model is not known";
    return std::nullopt;
  }
  const SavedRun run = load_saved_run(path);
  const Scenario& s = run.scenario;
  if (!s.disturbances.empty()) {
    why = "the run has disturbances, which its recorded force does not contain";
    return std::nullopt;
  }
  if (std::find(run.tape.actuator_limiting.begin(), run.tape.actuator_limiting.end(), 1) != run.tape.actuator_limiting.end()) {
    why = "the run's actuator limited its force (telemetry.csv's actuator_limiting), which the identifier's plant does not model";
    return std::nullopt;
  }
  const long long theta_delay = std::llround(s.sensors.theta.delay / s.dt), x_delay = std::llround(s.sensors.x.delay / s.dt);
  if (theta_delay != x_delay) {
    why = "the run's x and theta sensors have different delays (" + std::to_string(x_delay) + " and " +
          std::to_string(theta_delay) + " steps): no single input delay describes it";
    return std::nullopt;
  }
  HoldoutModel truth;
  truth.base = run.model;
  truth.values = model_parameter_values(run.model);
  at(truth.values, ParameterKey::actuator_gain) = s.actuator.gain;
  at(truth.values, ParameterKey::sensor_theta_offset) = s.sensors.theta.bias;
  truth.delay_steps = static_cast<int>(theta_delay);
  why = "the run's own model (" + std::to_string(s.model_override_changes.size()) +
        " model_overrides changes), actuator.gain " + format_audit_number(s.actuator.gain) + ", sensors.theta.bias " +
        format_audit_number(s.sensors.theta.bias) + " rad, delay " + std::to_string(theta_delay) + " steps";
  return truth;
}

void check_holdout_length(const ExperimentLog& log, double horizon, int max_delay_steps) {
  const size_t horizon_samples = static_cast<size_t>(std::llround(horizon / log.sample_interval));
  const size_t first_sample = static_cast<size_t>((max_delay_steps + log.substeps - 1) / log.substeps);
  if (first_sample + horizon_samples >= log.samples()) {
    throw Error(log.source + ": held-out log too short for one prediction window of " + format_double(horizon) + " s (" +
                std::to_string(log.samples()) + " samples of " + format_double(log.sample_interval) +
                " s; give --holdout-horizon a shorter one)");
  }
}

ReplayError holdout_prediction_error(const ExperimentLog& log, const HoldoutModel& model, double gravity, double horizon,
                                     double estimate_seconds, int max_delay_steps) {
  check_holdout_length(log, horizon, max_delay_steps);
  const size_t horizon_samples = static_cast<size_t>(std::llround(horizon / log.sample_interval));
  const size_t estimate_samples =
      std::clamp<size_t>(static_cast<size_t>(std::llround(estimate_seconds / log.sample_interval)), 3, horizon_samples + 1);
  // The windows' starting states from the measurements, as the fit's segments start.
  std::vector<ExperimentLog> one{log};
  const std::vector<Segment> starts = make_segments(one, static_cast<double>(estimate_samples) * log.sample_interval, max_delay_steps);
  PlantPrediction prediction(model.base, model.values, log.physics_step(), gravity, FrictionModel::smoothed);
  const double offset = at(model.values, ParameterKey::sensor_theta_offset);
  std::vector<Segment> windows;
  for (Segment s : starts) {
    if (s.first + horizon_samples >= log.samples()) break;
    estimate_state(prediction, log, s, estimate_samples, model.delay_steps, offset);
    s.count = horizon_samples + 1;
    windows.push_back(s);
  }
  return replay_on_bullet(model_with(model.base, model.values), log, 0, windows, gravity, at(model.values, ParameterKey::actuator_gain),
                          offset, model.delay_steps, horizon);
}

HoldoutResult check_holdout(const ExperimentLog& log, const HoldoutModel& fitted, const HoldoutModel& given,
                            const std::optional<HoldoutModel>& truth, const std::string& truth_description, double default_gravity,
                            double horizon, double estimate_seconds) {
  HoldoutResult r;
  r.source = log.source;
  r.horizon = horizon;
  r.estimate_seconds = estimate_seconds;
  r.truth_description = truth_description;
  const double gravity = log.gravity.value_or(default_gravity);
  // The same windows for every model: from the first sample the longest delay leaves a force for.
  const int max_delay = std::max({fitted.delay_steps, given.delay_steps, truth ? truth->delay_steps : 0});
  r.fitted = holdout_prediction_error(log, fitted, gravity, horizon, estimate_seconds, max_delay);
  r.given = holdout_prediction_error(log, given, gravity, horizon, estimate_seconds, max_delay);
  if (truth) {
    r.truth = holdout_prediction_error(log, *truth, gravity, horizon, estimate_seconds, max_delay);
    r.ratio_theta = ratio(r.fitted.rms_theta, r.truth->rms_theta);
    r.ratio_x = ratio(r.fitted.rms_x, r.truth->rms_x);
  }
  return r;
}

nlohmann::ordered_json holdout_json(const std::vector<HoldoutResult>& results) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const HoldoutResult& r : results) {
    nlohmann::ordered_json j{{"source", r.source},
                             {"horizon", r.horizon},
                             {"state_estimate_seconds", r.estimate_seconds},
                             {"method", "open-loop Bullet replay of the recorded force over each window, from the state each "
                                        "model estimates from the window's first state_estimate_seconds"},
                             {"fitted", error_json(r.fitted)},
                             {"given_model", error_json(r.given)}};
    j["true_model"] = r.truth ? error_json(*r.truth) : nlohmann::ordered_json(nullptr);
    j["true_model_is"] = r.truth_description;
    j["ratio_fitted_to_true"] = r.truth ? nlohmann::ordered_json{{"theta", *r.ratio_theta}, {"x", *r.ratio_x}} : nlohmann::ordered_json(nullptr);
    all.push_back(j);
  }
  return all;
}

void print_holdout(const std::vector<HoldoutResult>& results, std::ostream& out) {
  const auto n = [](double v) { return format_audit_number(v); };
  for (const HoldoutResult& r : results) {
    out << "  held out " << r.source << " (" << r.fitted.windows << " windows of " << n(r.fitted.horizon)
        << " s, open loop on Bullet): RMS theta " << n(r.fitted.rms_theta) << " rad, x " << n(r.fitted.rms_x)
        << " m (the model as given: theta " << n(r.given.rms_theta) << " rad, x " << n(r.given.rms_x) << " m)\n";
    if (r.truth) {
      out << "    the rig's true model on the same log: theta " << n(r.truth->rms_theta) << " rad, x " << n(r.truth->rms_x)
          << " m; fitted / true: theta " << n(*r.ratio_theta) << ", x " << n(*r.ratio_x) << "\n";
    } else {
      out << "    no true model to compare with: " << r.truth_description << "\n";
    }
  }
}

}  // namespace cartpole::identify
