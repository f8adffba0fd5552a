#include "src/identify/shooting_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole::identify {
namespace {

// Masses and inertia stay this far (in the fit's own units) above zero: a massless pole is not a
// cart-pole (derive_cart_pole() refuses it).
constexpr double kPositiveMargin = 1e-6;

// The plant for the latest variables, per log: the numeric differentiation of a segment varies its
// state with the same parameters, and neighbouring segments share them.
class PredictionCache {
 public:
  explicit PredictionCache(const ShootingSetup& setup) : setup_(setup) {}
  PlantPrediction& get(const std::vector<double>& variables, size_t log) {
    if (variables != variables_ || log != log_ || !prediction_) {
      prediction_.reset();
      const ExperimentLog& l = (*setup_.logs)[log];
      prediction_ = std::make_unique<PlantPrediction>(*setup_.base, values_of(setup_, variables), l.physics_step(),
                                                      setup_.gravity[log], FrictionModel::smoothed);
      variables_ = variables;
      log_ = log;
    }
    return *prediction_;
  }

 private:
  const ShootingSetup& setup_;
  std::vector<double> variables_;
  size_t log_ = 0;
  std::unique_ptr<PlantPrediction> prediction_;
};

struct SegmentCost {
  const ShootingSetup* setup;
  const Segment* segment;
  std::shared_ptr<PredictionCache> cache;

  bool operator()(double const* const* parameters, double* residuals) const {
    const size_t p = setup->free.size();
    const std::vector<double> variables(parameters[0], parameters[0] + p);
    const double* s = parameters[1];
    const ExperimentLog& log = (*setup->logs)[segment->log];
    std::vector<double> x, theta;
    try {
      PlantPrediction& prediction = cache->get(variables, segment->log);
      prediction.predict(log, segment->first, segment->count, JointState{s[0], s[2], s[1], s[3]}, setup->delay_steps, x, theta);
    } catch (const Error&) {
      return false;  // values that make no cart-pole: the solver steps back
    }
    const double offset = at(values_of(*setup, variables), ParameterKey::sensor_theta_offset);
    for (size_t k = 0; k < segment->count; ++k) {
      const size_t sample = segment->first + k;
      residuals[2 * k] = (x[k] - log.x[sample]) / setup->sigma_x;
      residuals[2 * k + 1] = (theta[k] + offset - log.theta[sample]) / setup->sigma_theta;
      if (!std::isfinite(residuals[2 * k]) || !std::isfinite(residuals[2 * k + 1])) return false;
    }
    return true;
  }
};

double velocity_estimate(const std::vector<double>& position, const std::vector<double>& logged, size_t k, double h) {
  if (!logged.empty()) return logged[k];
  const size_t lo = k == 0 ? 0 : k - 1, hi = std::min(position.size() - 1, k + 1);
  return (position[hi] - position[lo]) / (static_cast<double>(hi - lo) * h);
}

}  // namespace

std::vector<Segment> make_segments(const std::vector<ExperimentLog>& logs, double segment_seconds, int max_delay_steps) {
  std::vector<Segment> segments;
  for (size_t l = 0; l < logs.size(); ++l) {
    const ExperimentLog& log = logs[l];
    const size_t segment_samples = std::max<size_t>(3, static_cast<size_t>(std::llround(segment_seconds / log.sample_interval)));
    const size_t first_sample = static_cast<size_t>((max_delay_steps + log.substeps - 1) / log.substeps);
    const size_t n = log.samples();
    for (size_t first = first_sample; first + 2 < n; first += segment_samples) {
      // Consecutive segments, each sample in one; a short remainder joins the segment before.
      size_t count = std::min(segment_samples, n - first);
      if (n - (first + count) < segment_samples / 2) count = n - first;
      Segment s{l, first, count, {}};
      const double h = log.sample_interval;
      s.state = {log.x[first], log.theta[first], velocity_estimate(log.x, log.x_dot, first, h),
                 velocity_estimate(log.theta, log.theta_dot, first, h)};
      segments.push_back(s);
      if (first + count == n) break;
    }
  }
  return segments;
}

ParameterValues values_of(const ShootingSetup& setup, const std::vector<double>& variables) {
  ParameterValues v = setup.start;
  for (size_t i = 0; i < setup.free.size(); ++i) at(v, setup.free[i]) = variables[i] * setup.scale[i];
  return v;
}

ShootingProblem::ShootingProblem(const ShootingSetup& setup, std::vector<Segment>& segments, std::vector<double>& variables,
                                 Differences differences)
    : setup_(setup), segments_(segments), variables_(variables) {
  const int p = static_cast<int>(setup.free.size());
  auto cache = std::make_shared<PredictionCache>(setup);
  for (Segment& segment : segments_) {
    ceres::DynamicCostFunction* cost = nullptr;
    if (differences == Differences::central) {
      cost = new ceres::DynamicNumericDiffCostFunction<SegmentCost, ceres::CENTRAL>(new SegmentCost{&setup_, &segment, cache},
                                                                                  ceres::TAKE_OWNERSHIP);
    } else {
      cost = new ceres::DynamicNumericDiffCostFunction<SegmentCost, ceres::FORWARD>(new SegmentCost{&setup_, &segment, cache},
                                                                                  ceres::TAKE_OWNERSHIP);
    }
    cost->AddParameterBlock(p);
    cost->AddParameterBlock(4);
    cost->SetNumResiduals(static_cast<int>(2 * segment.count));
    problem_.AddResidualBlock(cost, nullptr, variables_.data(), segment.state.data());
  }
  for (int i = 0; i < p; ++i) {
    const ParameterInfo& pi = info(setup.free[static_cast<size_t>(i)]);
    if (std::isfinite(pi.lower_bound)) {
      const bool positive = is_mass_property(pi.key) || pi.key == ParameterKey::actuator_gain;
      problem_.SetParameterLowerBound(variables_.data(), i,
                                      pi.lower_bound / setup.scale[static_cast<size_t>(i)] + (positive ? kPositiveMargin : 0.0));
    }
  }
}

namespace {

class StopWhenAsked final : public ceres::IterationCallback {
 public:
  explicit StopWhenAsked(const std::function<bool()>& should_stop) : should_stop_(should_stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return should_stop_() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<bool()>& should_stop_;
};

}  // namespace

ceres::Solver::Summary ShootingProblem::solve(int max_iterations, const std::function<bool()>& should_stop) {
  // Ceres reports through glog on stderr ("Terminating: ..."); a failed solve is our own error
  // message instead (identification.cc), so glog keeps quiet below FATAL.
  FLAGS_minloglevel = google::GLOG_FATAL;
  ceres::Solver::Options options;
  StopWhenAsked stop(should_stop);
  if (should_stop) options.callbacks.push_back(&stop);
  options.linear_solver_type = ceres::DENSE_SCHUR;  // eliminates the segment states
  options.max_num_iterations = max_iterations;
  // Relative changes far below the statistical error (which is ~1e-3 of a value and more).
  options.function_tolerance = 1e-9;
  options.parameter_tolerance = 1e-9;
  options.gradient_tolerance = 1e-12;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem_, &summary);
  return summary;
}

void ShootingProblem::evaluate(std::vector<double>& residuals, ceres::CRSMatrix* jacobian) {
  ceres::Problem::EvaluateOptions options;
  options.parameter_blocks.push_back(variables_.data());
  for (Segment& s : segments_) options.parameter_blocks.push_back(s.state.data());
  double cost = 0.0;
  if (!problem_.Evaluate(options, &cost, &residuals, nullptr, jacobian)) {
    throw Error("the fit's Jacobian could not be evaluated at the optimum (a value there makes no cart-pole)");
  }
}

SegmentResiduals raw_residuals(const ShootingSetup& setup, const std::vector<Segment>& segments, const ParameterValues& values,
                               FrictionModel friction) {
  SegmentResiduals r;
  std::vector<double> x, theta;
  const double offset = at(values, ParameterKey::sensor_theta_offset);
  for (const Segment& s : segments) {
    const ExperimentLog& log = (*setup.logs)[s.log];
    PlantPrediction prediction(*setup.base, values, log.physics_step(), setup.gravity[s.log], friction);
    prediction.predict(log, s.first, s.count, JointState{s.state[0], s.state[2], s.state[1], s.state[3]}, setup.delay_steps, x, theta);
    for (size_t k = 0; k < s.count; ++k) {
      r.x.push_back(log.x[s.first + k] - x[k]);
      r.theta.push_back(log.theta[s.first + k] - offset - theta[k]);
    }
  }
  return r;
}

}  // namespace cartpole::identify
