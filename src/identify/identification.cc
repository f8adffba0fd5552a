#include "src/identify/identification.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ctime>
#include <set>

#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/number_format.h"
#include "cartpole/model/urdf_loader.h"
#include "src/identify/reduced_cart_pole.h"
#include "src/identify/shooting_problem.h"

namespace cartpole::identify {
namespace {

constexpr int kMaxIterations = 100;
// A delay trial starts from the fit at the delay one step shorter, which is close: it needs few
// iterations to rank.
constexpr int kMaxTrialIterations = 15;
// The refinement's segment length: joined from the fit's (--segment), when it is at most half.
constexpr double kRefinedSegmentSeconds = 1.0;
// The final refinement's smoothing of Coulomb friction, as a fraction of the fit's.
constexpr double kSharpening = 10.0;
// The delay search stops this many steps past the best delay so far.
constexpr int kDelaysPastTheBest = 2;

struct Choice {
  std::vector<ParameterKey> free;
  ParameterValues start{};
  std::vector<bool> fixed = std::vector<bool>(kParameterCount, false);
  bool search_delay = false;
  std::optional<int> fixed_delay;
};

double parse_number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw Error(SourceLocation{.key = where}, "expected a finite number, got '" + text + "'");
  return v;
}

Choice choose(const IdentifyOptions& options, const ParameterValues& model_values) {
  Choice c;
  c.start = model_values;
  std::set<std::string> fixed_names;
  for (const std::string& entry : options.fix) {
    const size_t eq = entry.find('=');
    const std::string where = "--fix " + entry;
    if (eq == std::string::npos) throw Error(SourceLocation{.key = where}, "expected KEY=VALUE, e.g. pole.mass=0.118");
    const std::string name = entry.substr(0, eq), text = entry.substr(eq + 1);
    if (!fixed_names.insert(name).second) throw Error(SourceLocation{.key = where}, name + " is fixed twice");
    if (name == kDelayKey) {
      const double steps = parse_number(text, where);
      if (steps < 0 || steps != std::floor(steps) || steps > 1e6) {
        throw Error(SourceLocation{.key = where}, "expected a whole number of physics steps >= 0, got '" + text + "'");
      }
      c.fixed_delay = static_cast<int>(steps);
      continue;
    }
    const ParameterKey key = parameter_key(name, where);
    const double value = parse_number(text, where);
    const ParameterInfo& pi = info(key);
    const bool positive = is_mass_property(key) || key == ParameterKey::actuator_gain;
    if (positive ? !(value > 0.0) : value < pi.lower_bound) {
      throw Error(SourceLocation{.key = where}, std::string(pi.name) + " must be " + (positive ? "> 0" : ">= " + format_double(pi.lower_bound)) + " [" +
                  pi.unit + "], got " + text);
    }
    at(c.start, key) = value;
    c.fixed[static_cast<size_t>(key)] = true;
  }
  const std::vector<std::string> names = options.fit.empty() ? default_fit_keys() : options.fit;
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const std::string where = "--fit " + name;
    if (!seen.insert(name).second) throw Error(SourceLocation{.key = where}, "given twice");
    if (fixed_names.count(name)) throw Error(SourceLocation{.key = where}, "also fixed with --fix " + name + "=...: fit it or fix it");
    if (name == kDelayKey) {
      c.search_delay = true;
      continue;
    }
    const ParameterKey key = parameter_key(name, where);
    c.free.push_back(key);
  }
  if (c.free.empty()) throw Error("--fit: nothing to fit (every parameter given is fixed or the delay)");
  std::sort(c.free.begin(), c.free.end());
  return c;
}

double scale_of(ParameterKey key, double value) { return std::abs(value) > 0.0 ? std::abs(value) : info(key).typical_scale; }

double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double e : v) sum += e * e;
  return v.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(v.size()));
}

// One fit at a fixed delay, in passes: each weighted by the residuals' RMS per channel of the pass
// before (a guess of 1e-3 at first), so that x and θ count by how well they are measured.
struct DelayFit {
  std::vector<Segment> segments;
  std::vector<double> variables;
  ShootingSetup setup;
  ceres::Solver::Summary summary;
  DelayTrial trial;
};

void fit_at_delay(DelayFit& f, int delay, int passes, int max_iterations, const std::function<bool()>& should_stop) {
  f.setup.delay_steps = delay;
  for (int pass = 0; pass < passes; ++pass) {
    ShootingProblem problem(f.setup, f.segments, f.variables);
    f.summary = problem.solve(max_iterations, should_stop);
    if (should_stop && should_stop()) throw Interrupted("identify: stopped during the fit: nothing was written");
    if (f.summary.termination_type == ceres::FAILURE || !f.summary.IsSolutionUsable()) {
      throw Error("the fit failed at delay " + std::to_string(delay) + " steps: " + f.summary.message +
                  " (is --model the rig's URDF, and do the logs' units match their headers?)");
    }
    const SegmentResiduals r = raw_residuals(f.setup, f.segments, values_of(f.setup, f.variables), FrictionModel::smoothed);
    f.trial.steps = delay;
    f.trial.sigma_x = std::max(rms(r.x), 1e-12);
    f.trial.sigma_theta = std::max(rms(r.theta), 1e-12);
    f.trial.log_likelihood = -0.5 * static_cast<double>(r.x.size()) *
                             (std::log(f.trial.sigma_x * f.trial.sigma_x) + std::log(f.trial.sigma_theta * f.trial.sigma_theta));
    f.setup.sigma_x = f.trial.sigma_x;
    f.setup.sigma_theta = f.trial.sigma_theta;
  }
}

// Groups of `group` consecutive segments of a log as one; a last group of fewer than half joins
// the one before.
std::vector<Segment> joined_segments(const std::vector<Segment>& segments, size_t group) {
  std::vector<Segment> joined;
  size_t in_group = 0;
  for (const Segment& s : segments) {
    const bool same_log = !joined.empty() && joined.back().log == s.log;
    if (same_log && in_group < group) {
      joined.back().count += s.count;
      ++in_group;
    } else {
      joined.push_back(s);
      in_group = 1;
    }
  }
  // Short last groups: merge into the group before (same log).
  std::vector<Segment> merged;
  for (size_t i = 0; i < joined.size(); ++i) {
    const bool last_of_log = i + 1 == joined.size() || joined[i + 1].log != joined[i].log;
    const bool short_group = last_of_log && !merged.empty() && merged.back().log == joined[i].log &&
                             2 * joined[i].count < merged.back().count;
    if (short_group) {
      merged.back().count += joined[i].count;
    } else {
      merged.push_back(joined[i]);
    }
  }
  return merged;
}

// The smoothed friction's velocity scale, divided by kSharpening, but no smaller than keeps the
// stiffness f / (smoothing · effective mass) of the sticking joint well inside RK4's stable range
// (λ·h <= 0.5). Returns whether it changed.
bool sharpen_smoothing(ShootingSetup& setup, const ParameterValues& values, double physics_step) {
  std::array<double, kParameterCount> v{};
  for (size_t k = 0; k < kParameterCount; ++k) v[k] = values[k];
  const ReducedCartPole<double> plant(reduced_geometry(*setup.base, setup.gravity.front()), v);
  if (!plant.valid()) return false;
  const double det = plant.total_mass * plant.pivot_inertia - (plant.P * plant.P + plant.Q * plant.Q);
  const double cart_mass = det / plant.pivot_inertia, pole_inertia = det / plant.total_mass;
  const double cart = std::max(setup.cart_smoothing / kSharpening, 2.0 * plant.cart_friction * physics_step / cart_mass);
  const double pole = std::max(setup.pole_smoothing / kSharpening, 2.0 * plant.pole_friction * physics_step / pole_inertia);
  const bool changed = cart < setup.cart_smoothing || pole < setup.pole_smoothing;
  setup.cart_smoothing = std::min(cart, setup.cart_smoothing);
  setup.pole_smoothing = std::min(pole, setup.pole_smoothing);
  return changed;
}

// d/d(value) of M + m, m·l and J + m·l² for the fitted keys.
void add_combinations(IdentificationResult& result, const FitStatistics& st, const std::vector<double>& scale) {
  const auto v = [&](ParameterKey k) { return result.parameter(k).value; };
  const double M = v(ParameterKey::cart_mass), m = v(ParameterKey::pole_mass), l = v(ParameterKey::pole_com),
               J = v(ParameterKey::pole_inertia);
  struct Def {
    const char* name;
    const char* unit;
    double value;
    std::array<double, 4> gradient;  // by M, m, l, J
  };
  const Def defs[] = {{"M + m", "kg", M + m, {1.0, 1.0, 0.0, 0.0}},
                      {"m·l", "kg·m", m * l, {0.0, l, m, 0.0}},
                      {"J + m·l²", "kg·m²", J + m * l * l, {0.0, l * l, 2.0 * m * l, 1.0}}};
  const ParameterKey mass_keys[4] = {ParameterKey::cart_mass, ParameterKey::pole_mass, ParameterKey::pole_com, ParameterKey::pole_inertia};
  for (const Def& d : defs) {
    CombinationResult c{d.name, d.unit, d.value, 0.0, false, false};
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(result.fitted.size()));
    for (size_t i = 0; i < result.fitted.size(); ++i) {
      for (int j = 0; j < 4; ++j) {
        if (result.fitted[i] == mass_keys[j] && d.gradient[static_cast<size_t>(j)] != 0.0) {
          g[static_cast<Eigen::Index>(i)] = d.gradient[static_cast<size_t>(j)] * scale[i];  // per fit variable
          c.involves_fitted = true;
        }
      }
    }
    if (c.involves_fitted) {
      const CombinationStatistics cs = combination_statistics(st, g);
      c.determined = cs.determined;
      c.standard_error = std::sqrt(std::max(cs.variance, 0.0));
    }
    result.combinations.push_back(c);
  }
}

}  // namespace

std::vector<std::string> default_fit_keys() {
  return {"cart.mass", "pole.com", "pole.inertia", "cart.damping", "pole.damping", "cart.friction", "pole.friction"};
}

IdentificationResult identify(const IdentifyOptions& options) {
  if (options.logs.empty()) throw Error("--log: required, not given");
  if (!(options.segment_seconds > 0.0)) throw Error("--segment: expected a duration > 0 s");
  if (!options.holdouts.empty() && !(options.holdout_horizon > 0.0)) throw Error("--holdout-horizon: expected a duration > 0 s");
  IdentificationResult result;
  result.model_path = options.model_path;
  result.model = load_model(options.model_path);
  const ParameterValues model_values = model_parameter_values(result.model);
  const Choice choice = choose(options, model_values);
  std::vector<ExperimentLog> logs;
  for (const std::string& path : options.logs) logs.push_back(read_experiment_log(path));
  result.physics_step = logs.front().physics_step();
  // The held-out logs are read (and refused) before the fit, so bad input costs no solve.
  std::vector<ExperimentLog> holdouts;
  std::vector<std::optional<HoldoutModel>> truths;
  std::vector<std::string> truth_descriptions;
  for (const std::string& path : options.holdouts) {
    const auto same_file = [&](const std::string& log) {
      std::error_code ec;
      return log == path || std::filesystem::equivalent(log, path, ec);
    };
    if (std::any_of(options.logs.begin(), options.logs.end(), same_file)) {
      throw Error("--holdout " + path + ": also given with --log (a held-out log must not be fitted)");
    }
    try {
      holdouts.push_back(read_experiment_log(path));
      truth_descriptions.emplace_back();
      truths.push_back(true_model_of_run(path, truth_descriptions.back()));
    } catch (const Interrupted&) {
      throw;
    } catch (const Error& e) {
      throw Error(std::string("--holdout ") + e.what());  // the file and line are in the message
    }
  }
  for (const ExperimentLog& log : holdouts) {
    if (std::abs(log.physics_step() - result.physics_step) > 1e-9 * result.physics_step) {
      throw Error("--holdout " + log.source + ": physics step " + format_double(log.physics_step()) + " s differs from " +
                  logs.front().source + "'s " + format_double(result.physics_step) + " s (the delay is counted in physics steps)");
    }
  }
  for (const ExperimentLog& log : logs) {
    if (std::abs(log.physics_step() - result.physics_step) > 1e-9 * result.physics_step) {
      throw Error(log.source + ": physics step " + format_double(log.physics_step()) + " s differs from " + logs.front().source +
                  "'s " + format_double(result.physics_step) + " s (the delay is counted in physics steps)");
    }
  }

  DelayFit base;
  base.setup.base = &result.model;
  base.setup.logs = &logs;
  for (const ExperimentLog& log : logs) base.setup.gravity.push_back(log.gravity.value_or(options.gravity));
  base.setup.free = choice.free;
  base.setup.start = choice.start;
  base.setup.loss = options.loss;
  base.setup.loss_scale = options.loss_scale;
  for (ParameterKey key : choice.free) {
    base.setup.scale.push_back(scale_of(key, at(choice.start, key)));
    base.variables.push_back(at(choice.start, key) / base.setup.scale.back());
  }
  const int max_delay = choice.search_delay ? options.max_delay_steps : choice.fixed_delay.value_or(0);
  for (const ExperimentLog& log : holdouts) {
    try {
      check_holdout_length(log, options.holdout_horizon, max_delay);
    } catch (const Error& e) {
      throw Error(std::string("--holdout ") + e.what());
    }
  }
  base.segments = make_segments(logs, options.segment_seconds, max_delay);
  if (base.segments.empty()) throw Error(logs.front().source + ": too short for one segment after the delay's " + std::to_string(max_delay) + " steps");

  const auto started = std::chrono::steady_clock::now();
  const std::clock_t cpu_started = std::clock();
  DelayFit best = base;
  if (choice.search_delay) {
    // Whole steps upward from 0, each fitted from its neighbour's fit (neighbouring delays fit
    // alike); the likelihood rises to the true delay and falls beyond it, so the search ends two
    // steps after the best without a better one.
    DelayFit previous = base;
    for (int d = 0; d <= options.max_delay_steps; ++d) {
      DelayFit trial = previous;
      fit_at_delay(trial, d, 1, d == 0 ? kMaxIterations : kMaxTrialIterations, options.should_stop);
      trial.trial.iterations = static_cast<int>(trial.summary.iterations.size());
      result.delay_trials.push_back(trial.trial);
      result.iterations += trial.trial.iterations;
      if (d == 0 || trial.trial.log_likelihood > best.trial.log_likelihood) best = trial;
      if (d >= best.trial.steps + kDelaysPastTheBest) break;
      previous = std::move(trial);
    }
  }
  // A searched delay's best trial already has the weights of its own residuals: one pass more.
  fit_at_delay(best, choice.search_delay ? best.trial.steps : max_delay, choice.search_delay ? 1 : 2, kMaxIterations,
               options.should_stop);
  result.iterations += static_cast<int>(best.summary.iterations.size());
  // The refinement, first: consecutive segments joined to about kRefinedSegmentSeconds, each
  // from the fitted state at its start. Short segments keep the fit from the model's values
  // stable; from the optimum, longer ones waste less of the data on initial states.
  const size_t group = static_cast<size_t>(std::llround(kRefinedSegmentSeconds / options.segment_seconds));
  result.segment_seconds = options.segment_seconds;
  if (options.loss != SegmentLoss::none) {
    result.loss = std::string(options.loss == SegmentLoss::huber ? "huber" : "cauchy") + " per segment, bending at a weighted RMS of " +
                  format_double(options.loss_scale);
  }
  if (group >= 2) {
    best.segments = joined_segments(best.segments, group);
    result.refined_segment_seconds = static_cast<double>(group) * options.segment_seconds;
    fit_at_delay(best, best.setup.delay_steps, 1, kMaxIterations, options.should_stop);
    result.iterations += static_cast<int>(best.summary.iterations.size());
  }
  // Then the same fit with the friction's smoothing sharpened toward the plants' exact
  // stick-slip, from the smooth fit's optimum (where the sharp cost has no plateaus to stall on).
  if (sharpen_smoothing(best.setup, values_of(best.setup, best.variables), result.physics_step)) {
    fit_at_delay(best, best.setup.delay_steps, 1, kMaxIterations, options.should_stop);
    result.iterations += static_cast<int>(best.summary.iterations.size());
  }
  result.solver_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.solver_cpu_seconds = static_cast<double>(std::clock() - cpu_started) / CLOCKS_PER_SEC;
  result.termination = ceres::TerminationTypeToString(best.summary.termination_type);
  result.delay_steps = best.setup.delay_steps;
  result.delay_searched = choice.search_delay;
  result.delay_fixed = choice.fixed_delay.has_value();
  result.sigma_x = best.setup.sigma_x;
  result.sigma_theta = best.setup.sigma_theta;
  result.cart_smoothing = best.setup.cart_smoothing;
  result.pole_smoothing = best.setup.pole_smoothing;
  result.segments = best.segments.size();

  // Statistics from the Jacobian at the optimum, weighted by the final noise levels.
  ShootingProblem problem(best.setup, best.segments, best.variables);
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian;
  problem.evaluate(residuals, &jacobian);
  std::vector<std::pair<size_t, size_t>> rows;
  size_t row = 0;
  for (const Segment& s : best.segments) {
    rows.emplace_back(row, 2 * s.count);
    row += 2 * s.count;
  }
  result.residuals = residuals.size();
  const FitStatistics st = fit_statistics(reduced_information(jacobian, residuals, choice.free.size(), rows));
  result.residual_variance = st.residual_variance;
  result.singular_values = st.singular_values;
  result.fitted = choice.free;
  const size_t p = choice.free.size();
  Eigen::VectorXd scale(static_cast<Eigen::Index>(p));
  for (size_t i = 0; i < p; ++i) scale[static_cast<Eigen::Index>(i)] = best.setup.scale[i];
  result.covariance = scale.asDiagonal() * st.covariance * scale.asDiagonal();

  const ParameterValues fitted_values = values_of(best.setup, best.variables);
  for (const ParameterInfo& pi : parameter_table()) {
    ParameterResult r{pi.key, at(model_values, pi.key), at(fitted_values, pi.key), ParameterResult::Role::model, true, 0.0, 0.0};
    if (choice.fixed[static_cast<size_t>(pi.key)]) r.role = ParameterResult::Role::fixed;
    for (size_t i = 0; i < p; ++i) {
      if (choice.free[i] != pi.key) continue;
      r.role = ParameterResult::Role::fitted;
      r.identifiable = st.identifiable[i];
      r.unseen_variance_ratio = st.unseen_variance_ratio[i];
      r.standard_error = std::sqrt(std::max(result.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)), 0.0));
    }
    result.parameters.push_back(r);
  }
  add_combinations(result, st, best.setup.scale);
  for (const ParameterResult& r : result.parameters) {
    if (r.role != ParameterResult::Role::fitted || r.identifiable) continue;
    std::string determined;
    for (const CombinationResult& c : result.combinations) {
      if (c.determined && c.involves_fitted) determined += (determined.empty() ? "" : ", ") + c.name;
    }
    result.notes.push_back(std::string(info(r.key).name) +
                           " is NOT identifiable from these logs: they determine only a combination of it with other fitted "
                           "parameters (the rigid-body equations depend on the masses only through M + m, m·l and J + m·l², "
                           "and a force gain scales all three)" +
                           (determined.empty() ? std::string() : "; the data determine " + determined) + "; fix one with --fix " +
                           info(r.key).name + "=VALUE (e.g. a scale reading)");
  }

  // Coulomb friction as the plants run it, no smoothing: the fit's values must explain the logs
  // as well with it.
  const SegmentResiduals exact = raw_residuals(best.setup, best.segments, fitted_values, FrictionModel::exact);
  result.exact_sigma_x = rms(exact.x);
  result.exact_sigma_theta = rms(exact.theta);
  if (result.exact_sigma_theta > 1.5 * result.sigma_theta || result.exact_sigma_x > 1.5 * result.sigma_x) {
    result.notes.push_back("with exact (unsmoothed) Coulomb friction the residuals grow from " + format_audit_number(result.sigma_theta) +
                           " to " + format_audit_number(result.exact_sigma_theta) +
                           " rad RMS: the smoothing matters for these logs (slow motion near zero velocity)");
  }

  const ModelDescription fitted_model = model_with(result.model, fitted_values);
  for (size_t l = 0; l < logs.size(); ++l) {
    const ExperimentLog& log = logs[l];
    ExperimentResult e;
    e.source = log.source;
    e.samples = log.samples();
    e.sample_interval = log.sample_interval;
    e.substeps = log.substeps;
    e.gravity = best.setup.gravity[l];
    const double gain = at(fitted_values, ParameterKey::actuator_gain), offset = at(fitted_values, ParameterKey::sensor_theta_offset);
    e.replay_fitted = replay_on_bullet(fitted_model, log, l, best.segments, e.gravity, gain, offset, result.delay_steps, options.replay_horizon);
    e.replay_given = replay_on_bullet(result.model, log, l, best.segments, e.gravity, 1.0, 0.0, 0, options.replay_horizon);
    result.experiments.push_back(e);
  }
  // Measured − residual is the prediction as measured; segments are in log and sample order.
  const SegmentResiduals fitted_residuals = raw_residuals(best.setup, best.segments, fitted_values, FrictionModel::smoothed);
  size_t k = 0;
  for (const Segment& s : best.segments) {
    ExperimentResult& e = result.experiments[s.log];
    const ExperimentLog& log = logs[s.log];
    for (size_t i = 0; i < s.count; ++i, ++k) {
      const size_t sample = s.first + i;
      e.t.push_back(log.t[sample]);
      e.measured_x.push_back(log.x[sample]);
      e.measured_theta.push_back(log.theta[sample]);
      e.predicted_x.push_back(log.x[sample] - fitted_residuals.x[k]);
      e.predicted_theta.push_back(log.theta[sample] - fitted_residuals.theta[k]);
    }
  }
  const HoldoutModel fitted_holdout{result.model, fitted_values, result.delay_steps}, given_holdout{result.model, model_values, 0};
  for (size_t h = 0; h < holdouts.size(); ++h) {
    result.holdouts.push_back(check_holdout(holdouts[h], fitted_holdout, given_holdout, truths[h], truth_descriptions[h], options.gravity,
                                            options.holdout_horizon, options.segment_seconds));
  }
  return result;
}

}  // namespace cartpole::identify
