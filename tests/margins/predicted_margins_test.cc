#include "src/margins/predicted_margins.h"

#include <gtest/gtest.h>

#include "controllers/baselines/lqr_controller.h"
#include "src/margins/loop_margins.h"

namespace cartpole {
namespace {

TEST(PredictedMargins, LqrOnTheTable1PlantUsesItsGainAndTheControlPeriod) {
  const Scenario scenario = load_scenario("scenarios/lqr_balance.yaml");
  const PredictedMargins p = predict_margins(scenario);
  ASSERT_FALSE(p.unavailable) << *p.unavailable;
  const auto controller = scenario.controller->make();
  const auto* lqr = dynamic_cast<const LqrController*>(controller.get());
  ASSERT_NE(lqr, nullptr);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(p.gain[static_cast<size_t>(i)], lqr->gain()[i]);
  EXPECT_EQ(p.loop.period, 1e-3);
  EXPECT_EQ(p.plant.pole_mass, 0.2);
  ASSERT_TRUE(p.riccati_solution.has_value());
  EXPECT_EQ(*p.riccati_solution, lqr->riccati_solution());
  // The cart joint's effort limit (1e6 N) is a saturation the analysis leaves out.
  ASSERT_EQ(p.assumptions.size(), 1u);
  EXPECT_EQ(p.assumptions[0].rfind("saturation: |F| <= 1000000 N", 0), 0u) << p.assumptions[0];
  EXPECT_GT(p.margins.gain_down, 0.3);
  EXPECT_LT(p.margins.gain_down, 0.45);
}

TEST(PredictedMargins, TheActuatorGainScalesTheGainMargins) {
  const PredictedMargins base = predict_margins(load_scenario("scenarios/lqr_balance.yaml"));
  const PredictedMargins doubled = predict_margins(load_scenario("scenarios/lqr_balance.yaml", {"actuator.gain=2"}));
  ASSERT_FALSE(doubled.unavailable);
  EXPECT_NEAR(doubled.margins.gain_down, base.margins.gain_down / 2.0, 1e-9);
  EXPECT_NEAR(*doubled.margins.gain_up, *base.margins.gain_up / 2.0, 1e-6);
}

TEST(PredictedMargins, ASensorDelayOfWholePeriodsIsInTheLoop) {
  const PredictedMargins base = predict_margins(load_scenario("scenarios/lqr_balance.yaml"));
  std::vector<std::string> delayed;
  for (const char* c : {"x", "x_dot", "theta", "theta_dot"}) delayed.push_back(std::string("sensors.") + c + ".delay=0.01");
  const PredictedMargins p = predict_margins(load_scenario("scenarios/lqr_balance.yaml", delayed));
  ASSERT_FALSE(p.unavailable) << *p.unavailable;
  EXPECT_EQ(p.loop.delay_steps, (std::vector<int>{10, 10, 10, 10}));
  // 10 ms of the loop's delay margin is used up.
  EXPECT_NEAR(*p.margins.delay_margin, *base.margins.delay_margin - 0.01, 2e-4);
}

TEST(PredictedMargins, PdIsLinearStateFeedbackWithTheSignsOfItsLaw) {
  const PredictedMargins p = predict_margins(load_scenario("tests/data/margins/pd_balance.yaml"));
  ASSERT_FALSE(p.unavailable) << *p.unavailable;
  EXPECT_EQ(p.gain, (std::array<double, 4>{-1.0, -2.0, -40.0, -4.0}));
  EXPECT_EQ(p.loop.period, 2e-3);  // 500 Hz
  EXPECT_FALSE(p.riccati_solution.has_value());
  EXPECT_GT(p.margins.gain_down, 0.0);
}

TEST(PredictedMargins, SaysWhyThereIsNone) {
  EXPECT_EQ(predict_margins(load_scenario("scenarios/paper_case1.yaml")).unavailable.value_or(""),
            "controller 'pct_rbfn' is not linear state feedback (F = -K s)");
  const PredictedMargins fd = predict_margins(load_scenario("scenarios/lab_track_lqr.yaml"));
  EXPECT_EQ(fd.unavailable.value_or(""),
            "sensors.x_dot.source finite_difference: velocities by differences are not in the linear analysis");
  const PredictedMargins unstable = predict_margins(load_scenario("scenarios/lqr_balance.yaml", {"actuator.gain=0.1"}));
  EXPECT_NE(unstable.unavailable.value_or("").find("the nominal closed loop is not stable"), std::string::npos);
}

}  // namespace
}  // namespace cartpole
