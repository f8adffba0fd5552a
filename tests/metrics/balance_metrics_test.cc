#include "cartpole/metrics/balance_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cartpole {
namespace {

// A hand-made tape: dt = 0.1 s, theta given per row, a constant force of 2 N.
Tape make_tape(const std::vector<double>& theta) {
  Tape tape;
  for (size_t k = 0; k < theta.size(); ++k) {
    tape.t.push_back(0.1 * static_cast<double>(k));
    tape.true_state.push_back({0.01 * static_cast<double>(k), 0.5, theta[k], 0.0});
    tape.sensed.push_back({});
    tape.force_command.push_back(3.0);
    tape.force_applied.push_back(2.0);
    tape.actuator_limiting.push_back(k == 1 ? 1 : 0);
  }
  return tape;
}

TEST(BalanceMetrics, IntegralsPeaksAndFinals) {
  const Tape tape = make_tape({0.2, -0.1, 0.05, 0.0, 0.0});
  const BalanceMetrics m = compute_balance_metrics(tape, 0.06, {});
  EXPECT_DOUBLE_EQ(m.duration, 0.4);
  EXPECT_DOUBLE_EQ(m.value("theta_peak_abs"), 0.2);
  EXPECT_DOUBLE_EQ(m.value("theta_undershoot"), 0.1);
  EXPECT_NEAR(m.value("theta_iae"), 0.1 * (0.2 + 0.1 + 0.05 + 0.0), 1e-15);
  EXPECT_NEAR(m.value("theta_ise"), 0.1 * (0.04 + 0.01 + 0.0025), 1e-15);
  EXPECT_NEAR(m.value("theta_itae"), 0.1 * (0.0 * 0.2 + 0.1 * 0.1 + 0.2 * 0.05), 1e-15);
  EXPECT_NEAR(m.value("theta_rms"), std::sqrt(m.value("theta_ise") / 0.4), 1e-15);
  EXPECT_NEAR(m.value("force_sq_integral"), 4.0 * 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(m.value("force_max_abs"), 2.0);
  EXPECT_NEAR(m.value("saturation_time"), 0.1, 1e-15);
  ASSERT_TRUE(m.find("settling_time").has_value());
  EXPECT_NEAR(*m.find("settling_time"), 0.2, 1e-15);  // |theta| > 0.06 last at row 1
  EXPECT_DOUBLE_EQ(m.value("cart_x_final"), 0.04);
  EXPECT_DOUBLE_EQ(m.value("cart_x_dot_final"), 0.5);
  EXPECT_DOUBLE_EQ(m.value("cart_x_max_abs"), 0.04);
}

TEST(BalanceMetrics, NotSettledWhenTheLastSampleIsOutsideTheBand) {
  const BalanceMetrics m = compute_balance_metrics(make_tape({0.0, 0.0, 0.3}), 0.01, {});
  EXPECT_FALSE(m.find("settling_time").has_value());
}

TEST(BalanceMetrics, UndershootUsesTheFirstExcursionWhenThetaStartsAtZero) {
  const BalanceMetrics m = compute_balance_metrics(make_tape({0.0, -0.05, 0.02, -0.01}), 0.01, {});
  EXPECT_DOUBLE_EQ(m.value("theta_undershoot"), 0.02);
}

TEST(BalanceMetrics, WindowPeakAndRecovery) {
  Tape tape = make_tape({0.0, 0.01, 0.08, 0.05, 0.02, 0.005, 0.0, 0.0});
  Schedule s;
  s.windows = {{0.05, 0.25}};  // rows 1 and 2 lie inside
  tape.disturbance_schedules = {s};
  const BalanceMetrics m = compute_balance_metrics(tape, 0.01, {"push"});
  ASSERT_EQ(m.windows.size(), 1u);
  EXPECT_EQ(m.windows[0].disturbance, "push");
  EXPECT_DOUBLE_EQ(m.windows[0].theta_peak_abs, 0.08);
  ASSERT_TRUE(m.windows[0].recovery_time.has_value());
  // From row 3 (t = 0.3, first at or after the window end); last outside the band is row 4.
  EXPECT_NEAR(*m.windows[0].recovery_time, 0.2, 1e-12);
}

TEST(BalanceMetrics, ControllerFinalValues) {
  Tape tape = make_tape({0.1, 0.0});
  tape.controller_channels = {"eta_hat", "g_hat"};
  tape.controller_values = {0.0, 3.25, 2.58, 1.0};
  const BalanceMetrics m = compute_balance_metrics(tape, 0.01, {});
  ASSERT_EQ(m.controller_final.size(), 2u);
  EXPECT_EQ(m.controller_final[0].first, "eta_hat");
  EXPECT_DOUBLE_EQ(m.controller_final[0].second, 2.58);
}

}  // namespace
}  // namespace cartpole
