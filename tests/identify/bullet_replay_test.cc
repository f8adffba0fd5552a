#include "src/identify/bullet_replay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/model/urdf_loader.h"
#include "src/identify/plant_prediction.h"

namespace cartpole::identify {
namespace {

// A noiseless log made by the closed-form plant replays on Bullet with the same model to within
// the engines' difference; a model with another cart mass is far off.
TEST(BulletReplay, TheTrueModelReplaysTheLogAndAWrongOneDoesNot) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  ExperimentLog log;
  log.sample_interval = 1e-3;
  for (size_t k = 0; k < 500; ++k) {
    log.t.push_back(static_cast<double>(k) * 1e-3);
    log.force.push_back(2.0 * std::sin(8.0 * log.t.back()));
  }
  PlantPrediction(model, model_parameter_values(model), 1e-3, 9.8, FrictionModel::exact)
      .predict(log, 0, log.samples(), JointState{0.0, 0.0, -0.05, 0.0}, 0, log.x, log.theta);
  const std::vector<Segment> segments = {{0, 0, 250, {0.0, -0.05, 0.0, 0.0}}, {0, 250, 250, {log.x[250], log.theta[250], 0.0, 0.0}}};
  const ReplayError same = replay_on_bullet(model, log, 0, {segments[0]}, 9.8, 1.0, 0.0, 0, 0.4);
  EXPECT_EQ(same.windows, 1u);
  EXPECT_NEAR(same.horizon, 0.4, 1e-12);
  EXPECT_LT(same.rms_theta, 1e-4);
  EXPECT_LT(same.rms_x, 1e-4);
  ModelDescription heavier = model;
  heavier.links[static_cast<size_t>(heavier.cart_link)].inertial->mass = 1.0;
  derive_cart_pole(heavier);
  const ReplayError wrong = replay_on_bullet(heavier, log, 0, {segments[0]}, 9.8, 1.0, 0.0, 0, 0.4);
  EXPECT_GT(wrong.rms_x, 100.0 * same.rms_x);
  // Windows start at every segment of the log.
  EXPECT_EQ(replay_on_bullet(model, log, 0, segments, 9.8, 1.0, 0.0, 0, 0.1).windows, 2u);
}

}  // namespace
}  // namespace cartpole::identify
