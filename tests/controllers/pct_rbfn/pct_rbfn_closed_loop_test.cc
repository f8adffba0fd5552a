// PCT-RBFN on the closed-form Table 1 plant against the reference table of controller.md:
// controller at 1 kHz with zero-order hold, plant RK4 at 1 ms, 20 s, ideal sensors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "src/plant/analytic_plant.h"
#include "tests/controllers/closed_loop.h"

namespace cartpole {
namespace {

using testing::ClosedLoopMetrics;
using testing::ClosedLoopOptions;
using testing::ClosedLoopRun;

ClosedLoopRun run_paper_case(const PctRbfnConfig& config, bool disturbed) {
  PctRbfnController controller(config);
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  ClosedLoopOptions options;
  if (disturbed) options.pole_torque = testing::paper_case2_pole_torque;
  return testing::run_closed_loop(controller, plant, options);
}

double final_eta_hat(const ClosedLoopRun& run) {
  // eta_hat is channel 8 (see PctRbfnController::channel_names()).
  return run.samples.back().channels.at(8);
}

// A metric against the table: prints actual, expected and the relative tolerance on mismatch.
void expect_relative(const std::string& name, double actual, double expected, double tolerance) {
  std::printf("  %-22s actual %-12.6g expected %-10.6g (%+.2f %%, tolerance %.0f %%)\n", name.c_str(),
              actual, expected, 100.0 * (actual - expected) / expected, 100.0 * tolerance);
  EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
      << name << ": actual " << actual << ", expected " << expected << " +- " << 100.0 * tolerance << " %";
}

struct ReferenceRow {
  double undershoot, rms_theta, iae_theta, ise_theta, max_abs_u, integral_u_squared, eta_hat, final_x;
};

void check_against_reference(const ClosedLoopRun& run, const ReferenceRow& reference, double x_tolerance) {
  const ClosedLoopMetrics m = testing::closed_loop_metrics(run);
  expect_relative("undershoot [rad]", m.undershoot, reference.undershoot, 0.03);
  expect_relative("rms theta [rad]", m.rms_theta, reference.rms_theta, 0.03);
  expect_relative("iae theta [rad s]", m.iae_theta, reference.iae_theta, 0.03);
  expect_relative("ise theta [rad^2 s]", m.ise_theta, reference.ise_theta, 0.03);
  expect_relative("max |u| [N]", m.max_abs_u, reference.max_abs_u, 0.10);
  expect_relative("int u^2 [N^2 s]", m.integral_u_squared, reference.integral_u_squared, 0.05);
  expect_relative("eta_hat(20) ", final_eta_hat(run), reference.eta_hat, 0.05);
  expect_relative("x(20) [m]", m.final_x, reference.final_x, x_tolerance);
  std::printf("  undershoot at t = %.4f s, x_dot(20) = %.5g m/s\n", m.undershoot_time, m.final_x_dot);
  // The table's timing notes: undershoot at ~0.34 s, max |u| within the first 3 ms.
  EXPECT_NEAR(m.undershoot_time, 0.34, 0.03);
  double max_after_3ms = 0.0;
  for (const auto& s : run.samples) {
    if (s.t > 0.003) max_after_3ms = std::max(max_after_3ms, std::abs(s.force));
  }
  EXPECT_LT(max_after_3ms, m.max_abs_u);
}

TEST(PctRbfnClosedLoop, Case1NominalMatchesReferenceTable) {
  const ClosedLoopRun run = run_paper_case(PctRbfnConfig{}, false);
  // x(20) is not in the tolerance list for case 1 (the table gives 0.50 to two digits): +-5 %.
  check_against_reference(run, {0.0726, 0.01293, 0.03896, 0.003345, 43.4, 16.85, 2.58, 0.50}, 0.05);
  // controller.md: the cart drifts, still moving ~1.7 cm/s at 20 s.
  EXPECT_NEAR(run.final_state.x_dot, 0.017, 0.003);
}

TEST(PctRbfnClosedLoop, Case2DisturbedMatchesReferenceTable) {
  const ClosedLoopRun run = run_paper_case(PctRbfnConfig{}, true);
  check_against_reference(run, {0.0726, 0.01295, 0.04345, 0.003356, 43.4, 151.6, 4.08, 524.3}, 0.01);
  // Per-window peaks of |theta| (the table gives them as approximate: +-10 %).
  const double windows[4][2] = {{2.5, 7.5}, {7.5, 12.5}, {12.5, 17.5}, {17.5, 20.0}};
  const double expected_peaks[4] = {0.0086, 0.0025, 0.0020, 0.0017};
  for (int i = 0; i < 4; ++i) {
    expect_relative("peak |theta| " + std::to_string(i), testing::peak_abs_theta(run, windows[i][0], windows[i][1]),
                    expected_peaks[i], 0.10);
  }
  // Holding theta = 0 against phi needs 3.67 N: the cart ends at ~52.4 m/s.
  EXPECT_NEAR(run.final_state.x_dot, 52.4, 0.6);
}

// The paper as printed (robust term |sigma3| eta_hat, no clamp, no projection) diverges: g_hat is
// driven through zero within a few ms at theta0 = 0.2, and the controller reports it.
TEST(PctRbfnClosedLoop, PaperLiteralPresetDivergesAndTheControllerSaysSo) {
  PctRbfnController controller(PctRbfnConfig::paper_literal());
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  plant.set_state({0.0, 0.0, 0.2, 0.0});
  double last_g_hat = 0.0, t = 0.0;
  bool faulted = false;
  for (int k = 0; k < 20000 && !faulted; ++k) {
    t = k * 1e-3;
    const JointState q = plant.state();
    try {
      const double force = controller.update({t, q.x, q.x_dot, q.theta, q.theta_dot});
      last_g_hat = controller.last_signals().g_hat;
      PlantInput input;
      input.cart_force = force;
      plant.step(input);
    } catch (const ControllerFault& fault) {
      faulted = true;
      EXPECT_NE(std::string(fault.what()).find("g_hat"), std::string::npos) << fault.what();
      std::printf("  paper_literal fault at t = %.3f s: %s\n", t, fault.what());
    }
  }
  ASSERT_TRUE(faulted) << "the paper_literal preset ran 20 s without a fault";
  EXPECT_LE(t, 0.010);                 // within a few ms
  EXPECT_GT(last_g_hat, 0.0);          // it was positive the step before the crossing
}

}  // namespace
}  // namespace cartpole
