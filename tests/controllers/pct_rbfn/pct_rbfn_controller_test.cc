#include "controllers/pct_rbfn/pct_rbfn_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/plant/analytic_plant.h"
#include "tests/controllers/closed_loop.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

constexpr double kM = 0.5, km = 0.2, kl = 0.5, kg0 = 9.8;

// controller.md eq. (8): theta_ddot = f + g u + phi with u = -F.
double true_f(double theta, double theta_dot) {
  const double D = 4.0 / 3.0 * kl * (kM + km) - km * kl * std::cos(theta) * std::cos(theta);
  return std::sin(theta) * (kg0 * (kM + km) - km * kl * theta_dot * theta_dot * std::cos(theta)) / D;
}
double true_g(double theta) {
  return std::cos(theta) / (4.0 / 3.0 * kl * (kM + km) - km * kl * std::cos(theta) * std::cos(theta));
}

std::size_t channel(const Controller& controller, const std::string& name) {
  const auto& names = controller.channel_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<std::size_t>(it - names.begin());
}

testing::ClosedLoopRun run(PctRbfnController& controller, double duration, bool disturbed = false) {
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  testing::ClosedLoopOptions options;
  options.duration = duration;
  if (disturbed) options.pole_torque = testing::paper_case2_pole_torque;
  return testing::run_closed_loop(controller, plant, options);
}

TEST(PctRbfnController, ExposesTheRequiredTelemetryChannels) {
  PctRbfnController controller{PctRbfnConfig{}};
  EXPECT_EQ(controller.type(), "pct_rbfn");
  for (const char* name : {"zeta1", "sigma1", "sigma2", "sigma3", "f_hat", "g_hat", "divisor", "u_r",
                           "eta_hat", "u", "clamp_active", "projection_active", "P_norm", "T_norm"}) {
    channel(controller, name);
  }
  EXPECT_EQ(controller.channel_values().size(), controller.channel_names().size());
  for (double value : controller.channel_values()) EXPECT_EQ(value, 0.0);
}

// The first two updates by hand. At theta = 0.2, theta_dot = 0, zeta1 = 0: sigma = (0, 0.2, 4.2),
// f_hat = 0, g_hat = sum h_j(0.2, 0), u_r = 0, so (29) gives u = -(6 * 4.2 + 108 * 0.2) / g_hat.
TEST(PctRbfnController, FirstUpdatesByHand) {
  PctRbfnController controller{PctRbfnConfig{}};
  const double sum_h = std::exp(-1.22) + std::exp(-0.37) + std::exp(-0.02) + std::exp(-0.17) + std::exp(-0.82);
  const double F = controller.update({0.0, 0.0, 0.0, 0.2, 0.0});
  const PctRbfnSignals& s = controller.last_signals();
  EXPECT_DOUBLE_EQ(s.sigma1, 0.0);
  EXPECT_DOUBLE_EQ(s.sigma2, 0.2);
  EXPECT_DOUBLE_EQ(s.sigma3, 4.2);
  EXPECT_DOUBLE_EQ(s.g_hat, sum_h);
  EXPECT_DOUBLE_EQ(s.divisor, sum_h);
  EXPECT_EQ(s.clamp_active, 0.0);
  EXPECT_DOUBLE_EQ(s.u, -46.8 / sum_h);
  EXPECT_DOUBLE_EQ(F, 46.8 / sum_h);  // F = -u > 0: the cart runs under a pole leaning to +x
  // Forward Euler of (23) and of zeta1.
  EXPECT_DOUBLE_EQ(controller.eta_hat(), 1e-3 * 4.0 * 4.2);
  EXPECT_DOUBLE_EQ(controller.zeta1(), 1e-3 * 0.2);
  EXPECT_NEAR(controller.p_hat().sum(), 1e-3 * 10.0 * 4.2 * sum_h, 1e-15);

  controller.update({1e-3, 0.0, 0.0, 0.2, 0.0});
  const PctRbfnSignals& s2 = controller.last_signals();
  EXPECT_DOUBLE_EQ(s2.sigma1, 2e-4);
  EXPECT_DOUBLE_EQ(s2.sigma2, 12.0 * 2e-4 + 0.2);
  EXPECT_DOUBLE_EQ(s2.sigma3, 12.0 * 0.2 + 9.0 * (12.0 * 2e-4 + 0.2));
  EXPECT_DOUBLE_EQ(s2.u_r, 1e-3 * 4.0 * 4.2 * std::tanh(s2.sigma3 / 0.05));
  EXPECT_DOUBLE_EQ(s2.f_hat, 1e-3 * 10.0 * 4.2 * (controller.network().activations(Eigen::Vector2d(0.2, 0.0)).squaredNorm()));
}

TEST(PctRbfnController, RobustTermVariants) {
  auto u_r_after_two_updates = [](RobustTerm term) {
    PctRbfnConfig config;
    config.robust_term = term;
    config.initial_eta_hat = 2.0;
    PctRbfnController controller(config);
    controller.update({0.0, 0.0, 0.0, -0.001, 0.0});  // sigma3 = -0.021
    return controller.last_signals().u_r;
  };
  const double sigma3 = -0.021;
  EXPECT_DOUBLE_EQ(u_r_after_two_updates(RobustTerm::tanh), 2.0 * std::tanh(sigma3 / 0.05));
  EXPECT_DOUBLE_EQ(u_r_after_two_updates(RobustTerm::sign), -2.0);
  EXPECT_DOUBLE_EQ(u_r_after_two_updates(RobustTerm::sat), 2.0 * sigma3 / 0.05);
  EXPECT_DOUBLE_EQ(u_r_after_two_updates(RobustTerm::paper_printed), 2.0 * 0.021);
  // d eta_hat/dt: r3 |sigma3| (corrected) versus the printed r3 sigma3.
  PctRbfnConfig printed = PctRbfnConfig::paper_literal();
  PctRbfnController literal(printed);
  literal.update({0.0, 0.0, 0.0, -0.001, 0.0});
  EXPECT_DOUBLE_EQ(literal.eta_hat(), 1e-3 * 4.0 * sigma3);
  PctRbfnController corrected{PctRbfnConfig{}};
  corrected.update({0.0, 0.0, 0.0, -0.001, 0.0});
  EXPECT_DOUBLE_EQ(corrected.eta_hat(), 1e-3 * 4.0 * -sigma3);
}

// Along a closed-loop trajectory the numerical derivatives of sigma1..3 match (10), (13), (16):
// sigma1' = -k1 sigma1 + sigma2, sigma2' = -k2 sigma2 + sigma3,
// sigma3' = (f - f_hat) + (g - g_hat) u + phi - u_r - k3 sigma3 (phi = 0 here; where the divisor
// is g_hat itself, i.e. the clamp is inactive).
TEST(PctRbfnController, SigmaDerivativesMatchTheCascadeEquations) {
  PctRbfnController controller{PctRbfnConfig{}};
  const testing::ClosedLoopRun r = run(controller, 5.0);
  const double dt = 1e-3, k1 = 12.0, k2 = 9.0, k3 = 6.0;
  const std::size_t i1 = channel(controller, "sigma1"), i2 = channel(controller, "sigma2"),
                    i3 = channel(controller, "sigma3"), i_f = channel(controller, "f_hat"),
                    i_g = channel(controller, "g_hat"), i_u = channel(controller, "u"),
                    i_ur = channel(controller, "u_r"), i_clamp = channel(controller, "clamp_active");
  double worst[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
  int checked = 0;
  for (std::size_t k = 50; k + 1 < r.samples.size(); ++k) {  // after the first 50 ms transient
    const auto& a = r.samples[k].channels;
    const auto& b = r.samples[k + 1].channels;
    const JointState& q = r.samples[k].state;
    EXPECT_DOUBLE_EQ(a[i_u], -r.samples[k].force);
    const double rates[3] = {(b[i1] - a[i1]) / dt, (b[i2] - a[i2]) / dt, (b[i3] - a[i3]) / dt};
    const double cascade[2] = {-k1 * a[i1] + a[i2], -k2 * a[i2] + a[i3]};
    for (int i = 0; i < 2; ++i) {
      worst[i] = std::max(worst[i], std::abs(rates[i] - cascade[i]));
      scale[i] = std::max(scale[i], std::abs(cascade[i]));
    }
    if (a[i_clamp] == 0.0) {
      const double predicted = (true_f(q.theta, q.theta_dot) - a[i_f]) + (true_g(q.theta) - a[i_g]) * a[i_u] -
                               a[i_ur] - k3 * a[i3];
      worst[2] = std::max(worst[2], std::abs(rates[2] - predicted));
      scale[2] = std::max(scale[2], std::abs(predicted));
      ++checked;
    }
  }
  std::printf("  max |numerical - predicted| sigma1' %.3g (scale %.3g), sigma2' %.3g (scale %.3g), "
              "sigma3' %.3g (scale %.3g) over %d samples\n",
              worst[0], scale[0], worst[1], scale[1], worst[2], scale[2], checked);
  EXPECT_GT(checked, 4000);
  // sigma1 is integrated by forward Euler from theta: its difference quotient is (10) exactly.
  // The others are forward differences against the rate at the left end: O(dt) ~ 1 % of scale.
  EXPECT_LE(worst[0], 1e-12 * scale[0]);
  EXPECT_LE(worst[1], 2e-2 * scale[1]);
  EXPECT_LE(worst[2], 2e-2 * scale[2]);
}

// The projection never lets g_hat fall below ghat_min through its own update; without it the
// same run does.
TEST(PctRbfnController, ProjectionKeepsGHatAboveItsLowerBound) {
  for (bool projection : {true, false}) {
    PctRbfnConfig config;
    config.ghat_projection = projection;
    PctRbfnController controller(config);
    AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
    plant.set_state({0.0, 0.0, 0.2, 0.0});
    double lowest_margin = std::numeric_limits<double>::infinity();
    int projected = 0;
    for (int k = 0; k < 3000; ++k) {
      const JointState q = plant.state();
      PlantInput input;
      input.cart_force = controller.update({k * 1e-3, q.x, q.x_dot, q.theta, q.theta_dot});
      const PctRbfnSignals& s = controller.last_signals();
      // g_hat at the same z after the update, i.e. the change this update made.
      const double g_after = controller.t_hat().dot(controller.network().activations(Eigen::Vector2d(q.theta, q.theta_dot)));
      if (s.g_hat >= config.ghat_min) lowest_margin = std::min(lowest_margin, g_after - config.ghat_min);
      if (s.projection_active != 0.0) ++projected;
      plant.step(input);
    }
    if (projection) {
      EXPECT_GT(projected, 0);
      EXPECT_GE(lowest_margin, -1e-12);
    } else {
      EXPECT_EQ(projected, 0);
      EXPECT_LT(lowest_margin, -0.1);  // the unprojected law drives g_hat well below ghat_min
    }
  }
}

TEST(PctRbfnController, ClampBoundsTheDivisor) {
  PctRbfnConfig config;
  config.ghat_projection = false;  // let g_hat go below the bound so the clamp has work to do
  PctRbfnController controller(config);
  const testing::ClosedLoopRun r = run(controller, 3.0);
  const std::size_t i_div = channel(controller, "divisor"), i_g = channel(controller, "g_hat"),
                    i_clamp = channel(controller, "clamp_active");
  int clamped = 0;
  for (const auto& s : r.samples) {
    EXPECT_GE(s.channels[i_div], config.ghat_min);
    EXPECT_EQ(s.channels[i_div], std::max(s.channels[i_g], config.ghat_min));
    EXPECT_EQ(s.channels[i_clamp], s.channels[i_g] < config.ghat_min ? 1.0 : 0.0);
    clamped += s.channels[i_clamp] != 0.0;
  }
  EXPECT_GT(clamped, 0);
  EXPECT_LT(std::abs(r.final_state.theta), 0.01);  // and the loop still balances
}

TEST(PctRbfnController, SameInputsGiveBitIdenticalOutputs) {
  PctRbfnController first{PctRbfnConfig{}}, second{PctRbfnConfig{}};
  const testing::ClosedLoopRun a = run(first, 3.0, true);
  const testing::ClosedLoopRun b = run(second, 3.0, true);
  const testing::ClosedLoopRun c = run(first, 3.0, true);  // the same instance again, after reset()
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].force, b.samples[k].force) << k;
    ASSERT_EQ(a.samples[k].force, c.samples[k].force) << k;
    ASSERT_EQ(a.samples[k].channels, b.samples[k].channels) << k;
    ASSERT_EQ(a.samples[k].channels, c.samples[k].channels) << k;
  }
}

TEST(PctRbfnController, ReportsNonFiniteInputsAndOutputs) {
  PctRbfnController controller{PctRbfnConfig{}};
  auto fault_of = [&](SensedState s) {
    try {
      controller.update(s);
    } catch (const ControllerFault& fault) {
      return std::string(fault.what());
    }
    return std::string();
  };
  EXPECT_THAT(fault_of({0.5, 0, 0, std::nan(""), 0}), HasSubstr("pct_rbfn at t = 0.5 s: sensed theta is not finite"));
  EXPECT_THAT(fault_of({0.5, 0, 0, 0, std::numeric_limits<double>::infinity()}),
              HasSubstr("sensed theta_dot is not finite"));
  EXPECT_THAT(fault_of({0.5, 0, 0, 0.1, 1e308}), HasSubstr("control (29) is not finite"));
  // x and x_dot are not inputs of this controller.
  EXPECT_NO_THROW(controller.update({0.5, std::nan(""), std::nan(""), 0.1, 0.0}));
}

TEST(PctRbfnController, ConstructorValidates) {
  PctRbfnConfig config;
  config.rbf_width = 0.0;
  EXPECT_THROW(PctRbfnController{config}, Error);
}

}  // namespace
}  // namespace cartpole
