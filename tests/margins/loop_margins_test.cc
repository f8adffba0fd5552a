#include "src/margins/loop_margins.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "controllers/baselines/riccati.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

constexpr double kPi = 3.14159265358979323846;

// x_{k+1} = 1.2 x_k + u_k at T = 1 s with u = -x: L(z) = 1/(z - 1.2). By hand: the closed-loop
// pole a - g is inside the unit circle for 0.2 < g < 2.2; |L| = 1 at cos ωT = 0.6, where
// L = (-0.6 - 0.8j), 53.13° from -1, a lag of 0.9273 rad = ωT: one period of delay; and
// max |S - 1/2| = |z - 2.2| / (2 |z - 0.2|) at z = -1 is 4/3, so α = 0.75.
SampledLoop first_order_loop() {
  const double a = std::log(1.2);
  Eigen::MatrixXd A(1, 1);
  A << a;
  Eigen::VectorXd B(1);
  B << a / 0.2;  // Bd = (e^a - 1)/a · B = 1
  Eigen::RowVectorXd K(1);
  K << 1.0;
  return make_sampled_loop(A, B, K, 1.0);
}

TEST(LoopMargins, FirstOrderLoopHasTheMarginsWorkedOutByHand) {
  const SampledLoop loop = first_order_loop();
  EXPECT_NEAR(loop.Ad(0, 0), 1.2, 1e-12);
  EXPECT_NEAR(loop.Bd(0), 1.0, 1e-12);
  const LoopMargins m = compute_loop_margins(loop);
  EXPECT_NEAR(m.gain_down, 0.2, 1e-9);
  ASSERT_TRUE(m.gain_up.has_value());
  EXPECT_NEAR(*m.gain_up, 2.2, 1e-9);
  ASSERT_TRUE(m.phase_margin_deg.has_value());
  EXPECT_NEAR(*m.phase_margin_deg, std::atan2(0.8, 0.6) * 180.0 / kPi, 1e-7);
  ASSERT_TRUE(m.delay_margin.has_value());
  EXPECT_NEAR(*m.delay_margin, 1.0, 1e-9);
  EXPECT_NEAR(m.disk_alpha, 0.75, 1e-9);
  EXPECT_NEAR(m.disk_gain_low, 1.25 / 2.75, 1e-9);
  EXPECT_NEAR(m.disk_gain_high, 2.2, 1e-9);
}

TEST(LoopMargins, OnePeriodOfDelayPutsTheFirstOrderLoopOnTheUnitCircle) {
  const SampledLoop loop = first_order_loop();
  // z^2 - 1.2 z + 1 = 0 has |z| = 1: the delay margin exactly.
  EXPECT_NEAR(closed_loop_spectral_radius(loop, 1.0, 1.0), 1.0, 1e-9);
  EXPECT_LT(closed_loop_spectral_radius(loop, 1.0, 0.9), 1.0);
  EXPECT_GT(closed_loop_spectral_radius(loop, 1.0, 1.1), 1.0);
  // A channel delay of one period is the same loop.
  const SampledLoop delayed = make_sampled_loop(loop.A, loop.B, loop.K, 1.0, {1});
  EXPECT_NEAR(closed_loop_spectral_radius(delayed, 1.0), 1.0, 1e-9);
  EXPECT_THROW(compute_loop_margins(delayed), Error);  // marginal: not a stable nominal loop
}

// The cart-pole of Table 1 under the LQR gain at 1 kHz: each gain margin is where an eigenvalue
// of Ad - g Bd K, computed here directly, crosses the unit circle.
TEST(LoopMargins, CartPoleGainMarginsAreWhereTheClosedLoopEigenvaluesCrossTheUnitCircle) {
  const LinearCartPole plant = linearize_upright(NominalCartPole{});
  const Eigen::Matrix4d Q = Eigen::Vector4d(10, 1, 100, 1).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd P = solve_continuous_riccati(plant.A, plant.B, Q, R);
  const Eigen::RowVectorXd K = (R.inverse() * plant.B.transpose() * P);
  const SampledLoop loop = make_sampled_loop(plant.A, plant.B, K, 1e-3);
  const LoopMargins m = compute_loop_margins(loop);
  auto radius = [&](double g) {
    const Eigen::MatrixXd closed = loop.Ad - g * loop.Bd * loop.K;
    return closed.eigenvalues().cwiseAbs().maxCoeff();
  };
  EXPECT_GT(m.gain_down, 0.0);
  EXPECT_LT(m.gain_down, 1.0);
  EXPECT_GT(radius(m.gain_down * (1 - 1e-4)), 1.0);
  EXPECT_LT(radius(m.gain_down * (1 + 1e-4)), 1.0);
  ASSERT_TRUE(m.gain_up.has_value());
  EXPECT_LT(radius(*m.gain_up * (1 - 1e-4)), 1.0);
  EXPECT_GT(radius(*m.gain_up * (1 + 1e-4)), 1.0);
  // LQR's guaranteed continuous-time margins hold approximately at 1 kHz: phase >= 60°, gain down to 1/2.
  ASSERT_TRUE(m.phase_margin_deg.has_value());
  EXPECT_GT(*m.phase_margin_deg, 55.0);
  EXPECT_LT(m.gain_down, 0.55);
  // The delay margin from the sweep is where the delayed closed loop loses stability.
  ASSERT_TRUE(m.delay_margin.has_value());
  EXPECT_LT(closed_loop_spectral_radius(loop, 1.0, 0.98 * *m.delay_margin), 1.0);
  EXPECT_GT(closed_loop_spectral_radius(loop, 1.0, 1.02 * *m.delay_margin), 1.0);
  // The disk's gain range lies within the true one.
  EXPECT_GE(m.disk_gain_low, m.gain_down);
  EXPECT_LE(m.disk_gain_high, *m.gain_up);
}

TEST(LoopMargins, BadShapesAndAnUnstableNominalLoopAreRefused) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, 0;
  EXPECT_THROW(make_sampled_loop(A, Eigen::VectorXd::Ones(3), Eigen::RowVectorXd::Ones(2), 1e-3), Error);
  EXPECT_THROW(make_sampled_loop(A, Eigen::VectorXd::Ones(2), Eigen::RowVectorXd::Ones(2), 0.0), Error);
  EXPECT_THROW(make_sampled_loop(A, Eigen::VectorXd::Ones(2), Eigen::RowVectorXd::Ones(2), 1e-3, {1}), Error);
  // u = +x on a double integrator (K negative): unstable.
  try {
    compute_loop_margins(make_sampled_loop(A, Eigen::VectorXd(Eigen::Vector2d(0, 1)), -Eigen::RowVectorXd::Ones(2), 1e-3));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not stable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cartpole
