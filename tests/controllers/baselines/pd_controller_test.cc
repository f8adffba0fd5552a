#include "controllers/baselines/pd_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "src/plant/analytic_plant.h"
#include "tests/controllers/closed_loop.h"

namespace cartpole {
namespace {

TEST(PdController, ForceIsTheWeightedSum) {
  PdConfig config;
  config.kp_x = 0.5;
  config.kd_x = 0.25;
  PdController controller(config);
  EXPECT_EQ(controller.type(), "pd");
  const double F = controller.update({0.0, 2.0, -4.0, 0.1, -0.3});
  EXPECT_DOUBLE_EQ(F, 40.0 * 0.1 + 4.0 * -0.3 + 0.5 * 2.0 + 0.25 * -4.0);
  EXPECT_EQ(controller.channel_values().back(), F);
}

TEST(PdController, BalancesThePoleOnTheClosedFormPlant) {
  PdController controller{PdConfig{}};
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  testing::ClosedLoopOptions options;
  options.duration = 5.0;
  const testing::ClosedLoopRun run = testing::run_closed_loop(controller, plant, options);
  EXPECT_LT(std::abs(run.final_state.theta), 1e-3);
  EXPECT_LT(std::abs(run.final_state.theta_dot), 1e-3);
}

TEST(PdController, BadGainsNameTheField) {
  PdConfig config;
  config.kd_theta = std::nan("");
  try {
    PdController controller(config);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("controller.kd_theta: must be a finite number"));
  }
  PdConfig c;
  set_config_field(pd_config_fields(), c, "kp_theta", "55");
  EXPECT_EQ(c.kp_theta, 55.0);
}

TEST(PdController, ReportsNonFiniteForce) {
  PdController controller{PdConfig{}};
  EXPECT_THROW(controller.update({0.0, 0.0, 0.0, std::nan(""), 0.0}), ControllerFault);
}

}  // namespace
}  // namespace cartpole
