#include "controllers/baselines/riccati.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

TEST(Riccati, ContinuousSolutionOfTheCartPoleHasATinyResidualAndStabilizes) {
  const LinearCartPole linear = linearize_upright(NominalCartPole{});
  const Eigen::Matrix4d Q = Eigen::Vector4d(10, 1, 100, 1).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd P = solve_continuous_riccati(linear.A, linear.B, Q, R);
  const double residual = continuous_riccati_relative_residual(linear.A, linear.B, Q, R, P);
  std::printf("  CARE relative residual %.3g\n", residual);
  EXPECT_LE(residual, 1e-9);
  EXPECT_LE((P - P.transpose()).norm(), 1e-12 * P.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
  const Eigen::MatrixXd K = R.inverse() * linear.B.transpose() * P;
  const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(linear.A - linear.B * K).eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(poles[i].real(), 0.0);
}

// A scalar CARE has a closed form: 2 a p - b^2 p^2 / r + q = 0, p = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
TEST(Riccati, ScalarCaseMatchesTheClosedForm) {
  const double a = 2.0, b = 0.5, q = 3.0, r = 0.7;
  const Eigen::MatrixXd P = solve_continuous_riccati(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                                                     Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
  EXPECT_NEAR(P(0, 0), r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b), 1e-12);
}

TEST(Riccati, DiscreteDesignAtASmallPeriodApproachesTheContinuousOne) {
  const LinearCartPole linear = linearize_upright(NominalCartPole{});
  const Eigen::Matrix4d Q = Eigen::Vector4d(10, 1, 100, 1).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const double dt = 1e-3;
  Eigen::MatrixXd Ad, Bd;
  discretize_zero_order_hold(linear.A, linear.B, dt, Ad, Bd);
  // Per-step weights Q dt, R dt make the discrete cost approximate the continuous integral.
  const Eigen::MatrixXd Pd = solve_discrete_riccati(Ad, Bd, Q * dt, R * dt);
  const double residual = discrete_riccati_relative_residual(Ad, Bd, Q * dt, R * dt, Pd);
  std::printf("  DARE relative residual %.3g\n", residual);
  EXPECT_LE(residual, 1e-9);
  const Eigen::MatrixXd Pc = solve_continuous_riccati(linear.A, linear.B, Q, R);
  EXPECT_LE((Pd - Pc).norm(), 1e-2 * Pc.norm());
}

TEST(Riccati, ZeroOrderHoldOfADoubleIntegrator) {
  Eigen::Matrix2d A;
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1);
  Eigen::MatrixXd Ad, Bd;
  discretize_zero_order_hold(A, B, 0.1, Ad, Bd);
  EXPECT_NEAR(Ad(0, 1), 0.1, 1e-15);
  EXPECT_NEAR(Bd(0, 0), 0.005, 1e-15);
  EXPECT_NEAR(Bd(1, 0), 0.1, 1e-15);
}

TEST(Riccati, UnstabilizablePairHasNoSolution) {
  const Eigen::MatrixXd A = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  const Eigen::MatrixXd B = Eigen::Vector2d(0.0, 1.0);  // the unstable mode is not actuated
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_THROW(solve_continuous_riccati(A, B, Q, R), Error);
  EXPECT_THROW(solve_discrete_riccati(Eigen::Vector2d(1.5, 0.5).asDiagonal(), B, Q, R), Error);
}

}  // namespace
}  // namespace cartpole
