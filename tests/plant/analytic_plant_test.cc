#include "src/plant/analytic_plant.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cartpole {
namespace {

// The paper's eq. 8 for the uniform rod: θ̈ = (g sinθ − cosθ (F + m l θ̇² sinθ)/(M+m)) /
// (l (4/3 − m cos²θ/(M+m))).
double paper_theta_ddot(double theta, double theta_dot, double F) {
  const double M = 0.5, m = 0.2, l = 0.5, g0 = 9.8;
  const double c = std::cos(theta), s = std::sin(theta);
  return (g0 * s - c * (F + m * l * theta_dot * theta_dot * s) / (M + m)) /
         (l * (4.0 / 3.0 - m * c * c / (M + m)));
}

TEST(AnalyticPlant, MatchesPaperEquation8ForTheUniformRod) {
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  for (double theta : {-1.0, -0.2, 0.0, 0.1, 0.7}) {
    for (double F : {-5.0, 0.0, 3.0}) {
      PlantInput input;
      input.cart_force = F;
      const JointState q{0.3, -0.2, theta, 1.5};
      const Eigen::Vector2d acc = plant.accelerations(q, input);
      EXPECT_NEAR(acc[1], paper_theta_ddot(theta, 1.5, F), 1e-12) << theta << " " << F;
    }
  }
}

TEST(AnalyticPlant, SignConventions) {
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  const JointState upright{};
  PlantInput push;
  push.cart_force = 1.0;
  EXPECT_LT(plant.accelerations(upright, push)[1], 0.0);  // +x force tips the pole back
  EXPECT_GT(plant.accelerations(upright, push)[0], 0.0);
  PlantInput torque;
  torque.link_torques.push_back({2, Eigen::Vector3d(0, 0.1, 0), Frame::world});
  EXPECT_GT(plant.accelerations(upright, torque)[1], 0.0);  // +y torque: θ̈ > 0
}

TEST(AnalyticPlant, Rk4ConservesEnergyOnAFreeSwing) {
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  plant.set_state({0, 0, 0.1, 0});
  const double e0 = plant.total_energy();
  for (int i = 0; i < 5000; ++i) plant.step({});
  EXPECT_NEAR(plant.total_energy(), e0, 1e-8);
  EXPECT_NEAR(plant.time(), 5.0, 1e-9);
}

}  // namespace
}  // namespace cartpole
