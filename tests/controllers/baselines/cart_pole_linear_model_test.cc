#include "cartpole/controllers/baselines/cart_pole_linear_model.h"

#include <gtest/gtest.h>

#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

// controller.md: g(0) = 2.727 N^-1 rad/s^2 and df/dtheta(0) = 18.71 s^-2 on Table 1.
TEST(CartPoleLinearModel, MatchesTheNominalValuesOfControllerMd) {
  const LinearCartPole linear = linearize_upright(NominalCartPole{});
  EXPECT_NEAR(linear.A(3, 2), 18.71, 0.005);
  EXPECT_NEAR(-linear.B[3], 2.727, 0.0005);  // theta_ddot = ... - g F
  EXPECT_EQ(linear.A(0, 1), 1.0);
  EXPECT_EQ(linear.A(2, 3), 1.0);
}

// The Jacobian of the closed-form plant at upright, by central differences.
TEST(CartPoleLinearModel, MatchesTheClosedFormPlantJacobian) {
  const LinearCartPole linear = linearize_upright(NominalCartPole{});
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  const double h = 1e-6;
  PlantInput none;
  for (int i = 0; i < 4; ++i) {
    double plus[4] = {0, 0, 0, 0}, minus[4] = {0, 0, 0, 0};
    plus[i] = h;
    minus[i] = -h;
    const Eigen::Vector2d a_plus = plant.accelerations({plus[0], plus[1], plus[2], plus[3]}, none);
    const Eigen::Vector2d a_minus = plant.accelerations({minus[0], minus[1], minus[2], minus[3]}, none);
    const Eigen::Vector2d column = (a_plus - a_minus) / (2 * h);
    EXPECT_NEAR(linear.A(1, i), column[0], 1e-6) << i;
    EXPECT_NEAR(linear.A(3, i), column[1], 1e-6) << i;
  }
  PlantInput push;
  push.cart_force = 1.0;
  const Eigen::Vector2d per_newton = plant.accelerations({}, push) - plant.accelerations({}, none);
  EXPECT_NEAR(linear.B[1], per_newton[0], 1e-12);
  EXPECT_NEAR(linear.B[3], per_newton[1], 1e-12);
}

}  // namespace
}  // namespace cartpole
