#include "src/identify/shooting_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "cartpole/model/urdf_loader.h"
#include "src/identify/fit_statistics.h"

namespace cartpole::identify {
namespace {

// A log made by the fit's own plant from known values: pushed by a sum of sines from 0.05 rad off
// upright, with Gaussian noise on x and θ.
ExperimentLog synthetic_log(const ModelDescription& base, const ParameterValues& truth, size_t samples, double noise) {
  ExperimentLog log;
  log.source = log.file = "synthetic";
  log.sample_interval = 1e-3;
  for (size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    log.t.push_back(t);
    log.force.push_back(3.0 * std::sin(9.0 * t) + 1.5 * std::sin(23.0 * t));
    log.line.push_back(k + 2);
  }
  PlantPrediction plant(base, truth, 1e-3, 9.8, FrictionModel::smoothed);
  plant.predict(log, 0, samples, JointState{0.0, 0.0, 0.05, 0.0}, 0, log.x, log.theta);
  std::mt19937 rng(17);
  std::normal_distribution<double> normal(0.0, noise);
  for (size_t k = 0; k < samples; ++k) {
    log.x[k] += normal(rng);
    log.theta[k] += normal(rng);
  }
  return log;
}

struct Fixture {
  ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues truth = model_parameter_values(base);
  std::vector<ExperimentLog> logs;
  ShootingSetup setup;
  std::vector<Segment> segments;
  std::vector<double> variables;

  explicit Fixture(double noise) {
    at(truth, ParameterKey::cart_mass) = 0.65;
    at(truth, ParameterKey::cart_damping) = 0.3;
    logs.push_back(synthetic_log(base, truth, 600, noise));
    setup.base = &base;
    setup.logs = &logs;
    setup.gravity = {9.8};
    setup.free = {ParameterKey::cart_mass, ParameterKey::cart_damping};
    setup.start = model_parameter_values(base);  // cart mass 0.5, no damping
    setup.scale = {0.5, 0.1};
    variables = {1.0, 0.0};
    setup.sigma_x = setup.sigma_theta = noise > 0.0 ? noise : 1e-3;
    segments = make_segments(logs, 0.25, 0);
  }
};

TEST(ShootingProblem, SegmentsCoverEverySampleOnceAfterTheLongestDelay) {
  Fixture f(0.0);
  ASSERT_EQ(f.segments.size(), 2u);  // 600 samples: 250, then 350 (a short remainder joins)
  EXPECT_EQ(f.segments[0].first, 0u);
  EXPECT_EQ(f.segments[0].count, 250u);
  EXPECT_EQ(f.segments[1].first, 250u);
  EXPECT_EQ(f.segments[1].count, 350u);
  const std::vector<Segment> delayed = make_segments(f.logs, 0.25, 3);
  EXPECT_EQ(delayed.front().first, 3u);
  EXPECT_EQ(delayed.back().first + delayed.back().count, 600u);
}

TEST(ShootingProblem, RecoversNoiselessValuesFromTheURDFsStart) {
  Fixture f(0.0);
  ShootingProblem problem(f.setup, f.segments, f.variables);
  const ceres::Solver::Summary summary = problem.solve(100);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  const ParameterValues fitted = values_of(f.setup, f.variables);
  EXPECT_NEAR(at(fitted, ParameterKey::cart_mass), 0.65, 1e-6);
  EXPECT_NEAR(at(fitted, ParameterKey::cart_damping), 0.3, 1e-5);
  EXPECT_NEAR(f.segments[1].state[1], f.logs[0].theta[250], 1e-9);  // the segment's θ at its start
}

// The reduced information matrix gives the covariance ceres::Covariance computes for the
// parameter block of the whole problem, segment states included.
TEST(ShootingProblem, StatisticsAgreeWithCeresCovariance) {
  Fixture f(2e-4);
  ShootingProblem problem(f.setup, f.segments, f.variables);
  problem.solve(100);
  ShootingProblem& central = problem;
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian;
  central.evaluate(residuals, &jacobian);
  std::vector<std::pair<size_t, size_t>> rows;
  size_t row = 0;
  for (const Segment& s : f.segments) {
    rows.emplace_back(row, 2 * s.count);
    row += 2 * s.count;
  }
  const FitStatistics st = fit_statistics(reduced_information(jacobian, residuals, 2, rows));

  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{f.variables.data(), f.variables.data()}};
  ASSERT_TRUE(covariance.Compute(blocks, &central.problem()));
  double c[4];
  covariance.GetCovarianceBlock(f.variables.data(), f.variables.data(), c);
  // Ceres' covariance is (JᵀJ)⁻¹ of the weighted residuals, without s².
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      EXPECT_NEAR(st.covariance(a, b) / st.residual_variance, c[2 * a + b], 1e-6 * std::abs(c[2 * a + a])) << a << b;
    }
  }
  EXPECT_NEAR(st.residual_variance, 1.0, 0.1);  // weights equal to the noise
}


// A glitch in one segment (a 2 cm jump in x for 0.1 s that no model explains) pulls the plain
// least-squares fit; the robust loss per segment (--loss) lets the clean segment decide.
TEST(ShootingProblem, ARobustLossKeepsAGlitchedSegmentFromPullingTheFit) {
  auto fitted_cart_mass = [](SegmentLoss loss) {
    Fixture f(1e-4);
    for (size_t k = 400; k < 500; ++k) f.logs[0].x[k] += 0.02;
    f.segments = make_segments(f.logs, 0.25, 0);
    f.setup.loss = loss;
    ShootingProblem problem(f.setup, f.segments, f.variables);
    const ceres::Solver::Summary summary = problem.solve(100);
    EXPECT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
    return at(values_of(f.setup, f.variables), ParameterKey::cart_mass);
  };
  const double plain = std::abs(fitted_cart_mass(SegmentLoss::none) - 0.65);
  const double cauchy = std::abs(fitted_cart_mass(SegmentLoss::cauchy) - 0.65);
  const double huber = std::abs(fitted_cart_mass(SegmentLoss::huber) - 0.65);
  std::printf("cart mass error: plain %.3g, huber %.3g, cauchy %.3g kg\n", plain, huber, cauchy);
  EXPECT_LT(cauchy, 0.5 * plain);
  EXPECT_LT(huber, plain);
}

}  // namespace
}  // namespace cartpole::identify
