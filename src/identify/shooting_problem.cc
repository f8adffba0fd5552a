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

// Automatic derivatives: one forward-mode pass of the segment with a Jet per variable and per
// initial state component carries the whole Jacobian, where numeric differences took p + 5
// simulations (p + 9 central) and still only approximated it.
constexpr int kDerivatives = static_cast<int>(kParameterCount) + 4;
using Jet = ceres::Jet<double, kDerivatives>;

template <typename T>
std::array<T, kParameterCount> values_in(const ShootingSetup& setup, const T* variables) {
  std::array<T, kParameterCount> v;
  for (size_t k = 0; k < kParameterCount; ++k) v[k] = T(setup.start[k]);
  for (size_t i = 0; i < setup.free.size(); ++i) v[static_cast<size_t>(setup.free[i])] = variables[i] * setup.scale[i];
  return v;
}

class SegmentCost final : public ceres::CostFunction {
 public:
  SegmentCost(const ShootingSetup& setup, const ReducedGeometry& geometry, const Segment& segment)
      : setup_(setup), geometry_(geometry), segment_(segment) {
    mutable_parameter_block_sizes()->push_back(static_cast<int>(setup.free.size()));
    mutable_parameter_block_sizes()->push_back(4);
    set_num_residuals(static_cast<int>(2 * segment.count));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const size_t p = setup_.free.size();
    if (jacobians == nullptr || (jacobians[0] == nullptr && jacobians[1] == nullptr)) {
      const double* s = parameters[1];
      return evaluate<double>(parameters[0], {s[0], s[1], s[2], s[3]}, [&](size_t row, const double& r) { residuals[row] = r; });
    }
    std::array<Jet, kParameterCount> variables;
    for (size_t i = 0; i < p; ++i) variables[i] = Jet(parameters[0][i], static_cast<int>(i));
    std::array<Jet, 4> state;
    for (size_t j = 0; j < 4; ++j) state[j] = Jet(parameters[1][j], static_cast<int>(p + j));
    return evaluate<Jet>(variables.data(), state, [&](size_t row, const Jet& r) {
      residuals[row] = r.a;
      if (jacobians[0] != nullptr) {
        for (size_t i = 0; i < p; ++i) jacobians[0][row * p + i] = r.v[static_cast<Eigen::Index>(i)];
      }
      if (jacobians[1] != nullptr) {
        for (size_t j = 0; j < 4; ++j) jacobians[1][row * 4 + j] = r.v[static_cast<Eigen::Index>(p + j)];
      }
    });
  }

 private:
  template <typename T, typename Out>
  bool evaluate(const T* variables, const std::array<T, 4>& state, Out&& out) const {
    using std::isfinite;
    const std::array<T, kParameterCount> v = values_in(setup_, variables);
    const ReducedCartPole<T> plant(geometry_, v, setup_.cart_smoothing, setup_.pole_smoothing);
    if (!plant.valid()) return false;  // values that make no cart-pole: the solver steps back
    const ExperimentLog& log = (*setup_.logs)[segment_.log];
    const T& offset = v[static_cast<size_t>(ParameterKey::sensor_theta_offset)];
    bool finite = true;
    plant.predict(log, segment_.first, segment_.count, state, setup_.delay_steps, log.physics_step(),
                  [&](size_t k, const T& x, const T& theta) {
                    const size_t sample = segment_.first + k;
                    const T rx = (x - log.x[sample]) / setup_.sigma_x;
                    const T rt = (theta + offset - log.theta[sample]) / setup_.sigma_theta;
                    finite = finite && isfinite(rx) && isfinite(rt);
                    out(2 * k, rx);
                    out(2 * k + 1, rt);
                  });
    return finite;
  }

  const ShootingSetup& setup_;
  const ReducedGeometry& geometry_;
  const Segment& segment_;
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

ShootingProblem::ShootingProblem(const ShootingSetup& setup, std::vector<Segment>& segments, std::vector<double>& variables)
    : setup_(setup), segments_(segments), variables_(variables) {
  const int p = static_cast<int>(setup.free.size());
  for (double g : setup.gravity) geometry_.push_back(reduced_geometry(*setup.base, g));
  for (Segment& segment : segments_) {
    // The squared norm of a segment's weighted residuals is about its residual count when the
    // residuals are noise; the loss bends where the RMS reaches loss_scale.
    const double bend = setup.loss_scale * std::sqrt(2.0 * static_cast<double>(segment.count));
    ceres::LossFunction* loss = nullptr;
    if (setup.loss == SegmentLoss::huber) loss = new ceres::HuberLoss(bend);
    if (setup.loss == SegmentLoss::cauchy) loss = new ceres::CauchyLoss(bend);
    problem_.AddResidualBlock(new SegmentCost(setup_, geometry_[segment.log], segment), loss, variables_.data(),
                              segment.state.data());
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
  std::array<double, kParameterCount> v{};
  for (size_t k = 0; k < kParameterCount; ++k) v[k] = values[k];
  std::vector<ReducedGeometry> geometry;
  for (double g : setup.gravity) geometry.push_back(reduced_geometry(*setup.base, g));
  for (const Segment& s : segments) {
    const ExperimentLog& log = (*setup.logs)[s.log];
    if (friction == FrictionModel::exact) {
      // The project's own plant and stepper, stick-slip events and all.
      PlantPrediction prediction(*setup.base, values, log.physics_step(), setup.gravity[s.log], friction);
      prediction.predict(log, s.first, s.count, JointState{s.state[0], s.state[2], s.state[1], s.state[3]}, setup.delay_steps, x,
                         theta);
    } else {
      // The fit's own model, at the fit's smoothing.
      x.resize(s.count);
      theta.resize(s.count);
      const ReducedCartPole<double> plant(geometry[s.log], v, setup.cart_smoothing, setup.pole_smoothing);
      plant.predict(log, s.first, s.count, s.state, setup.delay_steps, log.physics_step(), [&](size_t k, double xk, double tk) {
        x[k] = xk;
        theta[k] = tk;
      });
    }
    for (size_t k = 0; k < s.count; ++k) {
      r.x.push_back(log.x[s.first + k] - x[k]);
      r.theta.push_back(log.theta[s.first + k] - offset - theta[k]);
    }
  }
  return r;
}

}  // namespace cartpole::identify
