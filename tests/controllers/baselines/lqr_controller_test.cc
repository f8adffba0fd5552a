#include "controllers/baselines/lqr_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "src/plant/analytic_plant.h"
#include "tests/controllers/closed_loop.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

void expect_balances(LqrController& controller) {
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  testing::ClosedLoopOptions options;
  options.duration = 10.0;
  const testing::ClosedLoopRun run = testing::run_closed_loop(controller, plant, options);
  double max_abs_x = 0.0;
  for (const auto& s : run.samples) max_abs_x = std::max(max_abs_x, std::abs(s.state.x));
  std::printf("  %s LQR from theta0 = 0.2: max |x| %.4f m, |theta(10)| %.2e, |x(10)| %.2e\n",
              to_string(controller.config().design).c_str(), max_abs_x, std::abs(run.final_state.theta),
              std::abs(run.final_state.x));
  EXPECT_LT(std::abs(run.final_state.theta), 1e-4);
  EXPECT_LT(std::abs(run.final_state.x), 1e-2);   // returns to the origin
  EXPECT_LT(max_abs_x, 0.5);                      // and stays near it
}

TEST(LqrController, ContinuousDesignResidualAndPoles) {
  LqrController controller{LqrConfig{}};
  EXPECT_EQ(controller.type(), "lqr");
  std::printf("  K = [%.4f %.4f %.4f %.4f], residual %.3g\n", controller.gain()[0], controller.gain()[1],
              controller.gain()[2], controller.gain()[3], controller.riccati_relative_residual());
  EXPECT_LE(controller.riccati_relative_residual(), 1e-9);
  const Eigen::Vector4cd poles = controller.closed_loop_eigenvalues();
  for (int i = 0; i < 4; ++i) EXPECT_LT(poles[i].real(), 0.0) << poles[i];
  // Sign: a pole leaning toward +x needs F > 0.
  EXPECT_GT(controller.update({0.0, 0.0, 0.0, 0.1, 0.0}), 0.0);
}

TEST(LqrController, ContinuousDesignBalancesTheClosedFormPlant) {
  LqrController controller{LqrConfig{}};
  expect_balances(controller);
}

TEST(LqrController, DiscreteDesignAtTheControlPeriod) {
  LqrConfig config;
  config.design = LqrDesign::discrete;
  LqrController controller(config);
  EXPECT_LE(controller.riccati_relative_residual(), 1e-9);
  const Eigen::Vector4cd poles = controller.closed_loop_eigenvalues();
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(poles[i]), 1.0) << poles[i];
  expect_balances(controller);
}

TEST(LqrController, ChannelsSumToTheForce) {
  LqrController controller{LqrConfig{}};
  const double F = controller.update({0.0, 0.1, -0.2, 0.05, 0.3});
  const std::vector<double> values = controller.channel_values();
  ASSERT_EQ(values.size(), controller.channel_names().size());
  EXPECT_NEAR(values[0] + values[1] + values[2] + values[3], F, 1e-12);
  EXPECT_EQ(values[4], F);
}

TEST(LqrController, NominalParametersComeFromItsOwnConfig) {
  LqrConfig heavier;
  heavier.nominal.pole_mass = 0.4;
  heavier.nominal.pole_inertia_com = 0.4 / 12.0;
  EXPECT_NE(LqrController(heavier).gain()[2], LqrController(LqrConfig{}).gain()[2]);
}

TEST(LqrController, BadConfigNamesTheField) {
  auto error = [](auto change) {
    LqrConfig c;
    change(c);
    try {
      LqrController controller(c);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error([](LqrConfig& c) { c.r = 0.0; }), HasSubstr("controller.r: must be finite and > 0"));
  EXPECT_THAT(error([](LqrConfig& c) { c.q_theta = -1.0; }), HasSubstr("controller.q_theta"));
  EXPECT_THAT(error([](LqrConfig& c) { c.nominal.pole_com_distance = 0.0; }), HasSubstr("controller.pole_com_distance"));
  EXPECT_THAT(error([](LqrConfig& c) { c.nominal.gravity = std::nan(""); }), HasSubstr("controller.gravity"));
  EXPECT_THAT(error([](LqrConfig& c) { c.dt = -1.0; }), HasSubstr("controller.dt"));
  EXPECT_THAT(error([](LqrConfig& c) { c.nominal.cart_mass = -0.1; }), HasSubstr("controller.cart_mass: must be finite and >= 0"));
  EXPECT_THAT(error([](LqrConfig& c) {
                c.nominal.cart_mass = 0.0;
                c.nominal.pole_inertia_com = 0.0;
              }),
              HasSubstr("singular mass matrix"));
}

TEST(LqrController, MasslessNominalCartWithAPoleInertiaIsRegular) {
  LqrConfig c;
  c.nominal.cart_mass = 0.0;
  EXPECT_NO_THROW(LqrController{c});
}

TEST(LqrController, TypeTakesItsNominalFromTheContext) {
  const ControllerType type = lqr_controller_type();
  EXPECT_TRUE(type.uses_nominal);
  ASSERT_FALSE(type.fields.empty());
  EXPECT_EQ(type.fields.front().name, "nominal");
  ControllerContext context;
  NominalCartPole heavier;
  heavier.pole_mass = 0.4;
  context.nominal = heavier;
  const auto recipe = type.configure({}, context);
  const auto default_recipe = type.configure({}, ControllerContext{});
  std::unique_ptr<Controller> a = recipe->make(), b = default_recipe->make();
  EXPECT_EQ(dynamic_cast<LqrController&>(*a).config().nominal.pole_mass, 0.4);
  EXPECT_EQ(dynamic_cast<LqrController&>(*b).config().nominal.pole_mass, 0.2);
  for (const auto& [name, value] : recipe->resolved_fields()) EXPECT_NE(name, "pole_mass");
}

TEST(LqrController, FieldsByName) {
  LqrConfig c;
  set_config_field(lqr_config_fields(), c, "design", "discrete");
  set_config_field(lqr_config_fields(), c, "q_x", "2");
  EXPECT_EQ(c.design, LqrDesign::discrete);
  EXPECT_EQ(c.q_x, 2.0);
  EXPECT_THROW(set_config_field(lqr_config_fields(), c, "design", "hybrid"), Error);
  // The nominal is not a field of the table: the scenario resolves it (controller_nominal.h).
  EXPECT_THROW(set_config_field(lqr_config_fields(), c, "pole_mass", "0.3"), Error);
  for (const auto& field : lqr_config_fields()) EXPECT_EQ(field.get(c), field.get(c));
}

TEST(LqrController, ReportsNonFiniteSensedState) {
  LqrController controller{LqrConfig{}};
  EXPECT_THROW(controller.update({0.0, std::nan(""), 0.0, 0.0, 0.0}), ControllerFault);
}

}  // namespace
}  // namespace cartpole
