#include "src/identify/reduced_cart_pole.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/model/urdf_loader.h"

namespace cartpole::identify {
namespace {

ExperimentLog forced_log(size_t n, int substeps) {
  ExperimentLog log;
  log.sample_interval = 1e-3 * substeps;
  log.substeps = substeps;
  for (size_t k = 0; k < n; ++k) {
    log.t.push_back(static_cast<double>(k) * log.sample_interval);
    log.force.push_back(2.0 * std::sin(10.0 * log.t.back()) + 0.7 * std::sin(37.0 * log.t.back()));
    log.x.push_back(0.0);
    log.theta.push_back(0.0);
    log.line.push_back(k + 2);
  }
  return log;
}

std::array<double, kParameterCount> as_array(const ParameterValues& v) {
  std::array<double, kParameterCount> a{};
  for (size_t k = 0; k < kParameterCount; ++k) a[k] = v[k];
  return a;
}

// The fit's templated plant against the project's own (AnalyticPlant + FrictionalStepper with
// smoothed friction, PlantPrediction) at values far from the model's: every mass property,
// damping, friction, the gain and a delay, over 0.5 s from a large angle.
void expect_same_trajectory(const std::string& urdf, const ParameterValues& v, int substeps, int delay) {
  const ModelDescription base = load_model(urdf);
  const ExperimentLog log = forced_log(500 / static_cast<size_t>(substeps), substeps);
  const size_t first = static_cast<size_t>((delay + substeps - 1) / substeps);
  const size_t count = log.samples() - first;
  PlantPrediction reference(base, v, 1e-3, 9.81, FrictionModel::smoothed);
  std::vector<double> x, theta;
  reference.predict(log, first, count, JointState{0.05, -0.2, 0.4, 1.5}, delay, x, theta);
  const ReducedCartPole<double> plant(reduced_geometry(base, 9.81), as_array(v));
  ASSERT_TRUE(plant.valid());
  size_t compared = 0;
  plant.predict(log, first, count, {0.05, 0.4, -0.2, 1.5}, delay, 1e-3, [&](size_t k, double xk, double thetak) {
    EXPECT_NEAR(xk, x[k], 1e-12) << urdf << " sample " << k;
    EXPECT_NEAR(thetak, theta[k], 1e-12) << urdf << " sample " << k;
    ++compared;
  });
  EXPECT_EQ(compared, count);
}

TEST(ReducedCartPole, FollowsTheProjectsPlantAndStepperTo1e12) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::cart_mass) = 0.73;
  at(v, ParameterKey::pole_mass) = 0.17;
  at(v, ParameterKey::pole_com) = 0.41;
  at(v, ParameterKey::pole_inertia) = 0.013;
  at(v, ParameterKey::cart_damping) = 0.35;
  at(v, ParameterKey::pole_damping) = 0.004;
  at(v, ParameterKey::cart_friction) = 0.12;
  at(v, ParameterKey::pole_friction) = 0.001;
  at(v, ParameterKey::actuator_gain) = 0.9;
  expect_same_trajectory("models/cartpole.urdf", v, 1, 0);
  expect_same_trajectory("models/cartpole.urdf", v, 2, 3);
}

// Models with a tip mass welded to the pole, a rotated and offset pole frame and a rotated
// inertial: the offsets of the reduction (what welded links add) and its projections.
TEST(ReducedCartPole, FollowsThePlantForModelsWithWeldedLinks) {
  for (const char* urdf : {"models/cartpole_variant.urdf", "tests/data/urdf/accepted/tip_mass_welded_to_pole.urdf", "tests/data/urdf/minimal_valid.urdf"}) {
    const ModelDescription base = load_model(urdf);
    ParameterValues v = model_parameter_values(base);
    at(v, ParameterKey::cart_mass) *= 1.3;
    at(v, ParameterKey::pole_com) *= 0.8;
    at(v, ParameterKey::pole_inertia) *= 1.2;
    at(v, ParameterKey::cart_damping) = 0.2;
    expect_same_trajectory(urdf, v, 1, 2);
  }
}

// The Jets carry the derivatives of the trajectory: they agree with central differences.
TEST(ReducedCartPole, JetDerivativesAgreeWithDifferences) {
  using Jet = ceres::Jet<double, 2>;
  const ModelDescription base = load_model("models/cartpole.urdf");
  const ReducedGeometry g = reduced_geometry(base, 9.8);
  const ExperimentLog log = forced_log(200, 1);
  const ParameterValues v0 = model_parameter_values(base);
  const auto final_theta = [&](double com, double friction) {
    ParameterValues v = v0;
    at(v, ParameterKey::pole_com) = com;
    at(v, ParameterKey::cart_friction) = friction;
    double theta = 0.0;
    ReducedCartPole<double>(g, as_array(v)).predict(log, 0, 200, {0.0, 0.1, 0.02, 0.0}, 0, 1e-3,
                                                    [&](size_t, double, double t) { theta = t; });
    return theta;
  };
  std::array<Jet, kParameterCount> v;
  for (size_t k = 0; k < kParameterCount; ++k) v[k] = Jet(v0[k]);
  v[static_cast<size_t>(ParameterKey::pole_com)] = Jet(0.5, 0);
  v[static_cast<size_t>(ParameterKey::cart_friction)] = Jet(0.1, 1);
  Jet theta;
  ReducedCartPole<Jet>(g, v).predict(log, 0, 200, {Jet(0.0), Jet(0.1), Jet(0.02), Jet(0.0)}, 0, 1e-3,
                                     [&](size_t, const Jet&, const Jet& t) { theta = t; });
  const double h = 1e-6;
  EXPECT_NEAR(theta.v[0], (final_theta(0.5 + h, 0.1) - final_theta(0.5 - h, 0.1)) / (2 * h), 1e-6 * std::abs(theta.v[0]) + 1e-8);
  EXPECT_NEAR(theta.v[1], (final_theta(0.5, 0.1 + h) - final_theta(0.5, 0.1 - h)) / (2 * h), 1e-6 * std::abs(theta.v[1]) + 1e-8);
}

}  // namespace
}  // namespace cartpole::identify
