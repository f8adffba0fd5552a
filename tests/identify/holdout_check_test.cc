#include "src/identify/holdout_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "src/identify/plant_prediction.h"

namespace cartpole::identify {
namespace {

using ::testing::HasSubstr;

// A pole hanging down (stable: an open-loop prediction does not diverge) shaken by a chirp,
// recorded by the closed-form plant with exact friction and 1e-4 of deterministic noise.
ExperimentLog hanging_log(const HoldoutModel& truth, size_t samples) {
  ExperimentLog log;
  log.source = "hanging.csv";
  log.sample_interval = 1e-3;
  for (size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    log.t.push_back(t);
    log.force.push_back(3.0 * std::sin(2.0 * std::numbers::pi * (0.5 * t + 0.5 * t * t)));
  }
  PlantPrediction(truth.base, truth.values, 1e-3, 9.8, FrictionModel::exact)
      .predict(log, 0, samples, JointState{0.0, 0.0, std::numbers::pi - 0.1, 0.0}, 0, log.x, log.theta);
  unsigned state = 12345;
  const auto noise = [&] {
    state = state * 1103515245u + 12345u;
    return 1e-4 * (static_cast<double>((state >> 8) % 2001) / 1000.0 - 1.0);
  };
  for (size_t k = 0; k < samples; ++k) {
    log.x[k] += noise();
    log.theta[k] += noise();
  }
  return log;
}

HoldoutModel table1() {
  HoldoutModel m;
  m.base = load_model("models/cartpole.urdf");
  m.values = model_parameter_values(m.base);
  at(m.values, ParameterKey::cart_damping) = 0.3;
  return m;
}

TEST(HoldoutCheck, TheTrueModelPredictsTheLogAndAWrongOneDoesNot) {
  const HoldoutModel truth = table1();
  const ExperimentLog log = hanging_log(truth, 3000);
  const ReplayError same = holdout_prediction_error(log, truth, 9.8, 2.0, 0.25, 0);
  // Windows every 0.25 s that fit 2 s into 3 s: starting at 0, 0.25, 0.5 and 0.75 s.
  EXPECT_EQ(same.windows, 4u);
  EXPECT_NEAR(same.horizon, 2.0, 1e-12);
  EXPECT_LT(same.rms_theta, 5e-4) << "noise 1e-4 and the engines' difference";
  EXPECT_LT(same.rms_x, 5e-4);
  HoldoutModel heavier = truth;
  at(heavier.values, ParameterKey::cart_mass) *= 1.2;
  const ReplayError wrong = holdout_prediction_error(log, heavier, 9.8, 2.0, 0.25, 0);
  EXPECT_GT(wrong.rms_x, 10.0 * same.rms_x);
  EXPECT_GT(wrong.rms_theta, 10.0 * same.rms_theta);
}

TEST(HoldoutCheck, ComparesTheFittedModelWithTheTruthOnTheSameWindows) {
  const HoldoutModel truth = table1();
  HoldoutModel given = truth;
  at(given.values, ParameterKey::cart_damping) = 0.0;
  const ExperimentLog log = hanging_log(truth, 2600);
  const HoldoutResult r = check_holdout(log, truth, given, truth, "the truth", 9.8, 2.0, 0.25);
  ASSERT_TRUE(r.truth && r.ratio_theta && r.ratio_x);
  EXPECT_EQ(*r.ratio_theta, 1.0);
  EXPECT_EQ(*r.ratio_x, 1.0);
  EXPECT_EQ(r.fitted.windows, 3u);
  EXPECT_GT(r.given.rms_x, 3.0 * r.fitted.rms_x) << "undamped, the cart runs off";
  const nlohmann::ordered_json j = holdout_json({r});
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["source"], "hanging.csv");
  EXPECT_EQ(j[0]["ratio_fitted_to_true"]["theta"], 1.0);
  EXPECT_EQ(j[0]["true_model_is"], "the truth");
  EXPECT_EQ(j[0]["fitted"]["windows"], 3);
  std::ostringstream printed;
  print_holdout({r}, printed);
  EXPECT_THAT(printed.str(), HasSubstr("held out hanging.csv (3 windows of 2 s"));
  EXPECT_THAT(printed.str(), HasSubstr("fitted / true: theta 1, x 1"));

  const HoldoutResult without = check_holdout(log, truth, given, std::nullopt, "a CSV log: its true model is not known", 9.8, 2.0, 0.25);
  EXPECT_TRUE(holdout_json({without})[0]["true_model"].is_null());
  std::ostringstream none;
  print_holdout({without}, none);
  EXPECT_THAT(none.str(), HasSubstr("no true model to compare with: a CSV log"));
}

TEST(HoldoutCheck, ALogShorterThanOneWindowIsRefusedByName) {
  const HoldoutModel truth = table1();
  const ExperimentLog log = hanging_log(truth, 1500);
  EXPECT_THAT([&] { holdout_prediction_error(log, truth, 9.8, 2.0, 0.25, 0); },
              ::testing::ThrowsMessage<Error>(HasSubstr("hanging.csv: held-out log too short for one prediction window of 2 s (1500 samples")));
}

TEST(HoldoutCheck, OnlyARunDirectoryHasATrueModel) {
  std::string why;
  EXPECT_FALSE(true_model_of_run("tests/data/identify/good_log.csv", why));
  EXPECT_EQ(why, "a CSV log: its true model is not known");
}

}  // namespace
}  // namespace cartpole::identify
