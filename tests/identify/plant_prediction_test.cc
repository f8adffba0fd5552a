#include "src/identify/plant_prediction.h"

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
    log.force.push_back(2.0 * std::sin(10.0 * log.t.back()));
    log.x.push_back(0.0);
    log.theta.push_back(0.0);
    log.line.push_back(k + 2);
  }
  return log;
}

// The exact-friction prediction is the analytic engine's own step: the same plant and stepper.
TEST(PlantPrediction, ExactFrictionFollowsTheAnalyticPlant) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::cart_damping) = 0.3;
  at(v, ParameterKey::cart_friction) = 0.2;
  at(v, ParameterKey::pole_damping) = 0.002;
  const ExperimentLog log = forced_log(400, 2);
  PlantPrediction prediction(base, v, 1e-3, 9.8, FrictionModel::exact);
  std::vector<double> x, theta;
  const JointState start{0.0, 0.0, 0.1, 0.0};
  prediction.predict(log, 0, log.samples(), start, 0, x, theta);

  AnalyticPlantConfig config;
  config.dt = 1e-3;
  AnalyticPlant plant(model_with(base, v), config);
  plant.set_state(start);
  for (size_t k = 0; k + 1 < log.samples(); ++k) {
    EXPECT_NEAR(plant.state().x, x[k], 1e-12) << k;
    EXPECT_NEAR(plant.state().theta, theta[k], 1e-12) << k;
    for (int s = 0; s < 2; ++s) {
      PlantInput input;
      input.cart_force = log.force[k];
      plant.step(input);
    }
  }
}

TEST(PlantPrediction, DelayShiftsTheForceByWholeStepsAndGainScalesIt) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::actuator_gain) = 0.5;
  const ExperimentLog log = forced_log(10, 2);
  const PlantPrediction prediction(base, v, 1e-3, 9.8, FrictionModel::smoothed);
  EXPECT_EQ(prediction.applied_force(log, 6, 0), 0.5 * log.force[3]);
  EXPECT_EQ(prediction.applied_force(log, 6, 1), 0.5 * log.force[2]);  // step 5 is in sample 2
  EXPECT_EQ(prediction.applied_force(log, 6, 3), 0.5 * log.force[1]);
  EXPECT_EQ(prediction.applied_force(log, 1, 3), 0.5 * log.force[0]);  // before the log: its first force
}

// Smoothed friction tends to the exact one as the motion stays away from zero velocity.
TEST(PlantPrediction, SmoothedFrictionMatchesExactWhileSliding) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::cart_friction) = 0.2;
  const ExperimentLog log = forced_log(100, 1);
  std::vector<double> xs, ts, xe, te;
  const JointState start{0.0, 1.0, 0.05, 0.0};  // sliding at 1 m/s
  PlantPrediction(base, v, 1e-3, 9.8, FrictionModel::smoothed).predict(log, 0, 100, start, 0, xs, ts);
  PlantPrediction(base, v, 1e-3, 9.8, FrictionModel::exact).predict(log, 0, 100, start, 0, xe, te);
  EXPECT_NEAR(xs.back(), xe.back(), 1e-9);
  EXPECT_NEAR(ts.back(), te.back(), 1e-9);
}

}  // namespace
}  // namespace cartpole::identify
