#include "src/margins/lyapunov_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "controllers/baselines/riccati.h"

namespace cartpole {
namespace {

TEST(LyapunovRegion, TheNonlinearEquationsLinearizeToTheNominalModel) {
  const NominalCartPole p;
  const LinearCartPole linear = linearize_upright(p);
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = h;
    const Eigen::Vector4d column = (cart_pole_derivative(p, e, 0.0) - cart_pole_derivative(p, -e, 0.0)) / (2 * h);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(column[i], linear.A(i, j), 1e-6) << i << "," << j;
  }
  const Eigen::Vector4d b = (cart_pole_derivative(p, Eigen::Vector4d::Zero(), 1.0) -
                             cart_pole_derivative(p, Eigen::Vector4d::Zero(), -1.0)) / 2.0;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(b[i], linear.B[i], 1e-12);
}

TEST(LyapunovRegion, VDotIsNegativeInsideTheLevelSetItFinds) {
  const NominalCartPole p;
  const LinearCartPole linear = linearize_upright(p);
  const Eigen::Matrix4d Q = Eigen::Vector4d(10, 1, 100, 1).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::Matrix4d P = solve_continuous_riccati(linear.A, linear.B, Q, R);
  const Eigen::RowVector4d K = R.inverse() * linear.B.transpose() * P;
  const std::array<double, 4> gain{K[0], K[1], K[2], K[3]};
  const LyapunovRegion region =
      lyapunov_region(p, P, gain, std::numeric_limits<double>::infinity(), 4000, 300);
  ASSERT_GT(region.level, 0.0);
  // Fresh samples (another generator) inside the level set: V-dot < 0 at every one.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix4d to_state = Eigen::Matrix4d(Eigen::LLT<Eigen::Matrix4d>(P).matrixL()).transpose().inverse();
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector4d u(normal(rng), normal(rng), normal(rng), normal(rng));
    const double scale = 0.97 * std::sqrt(region.level) * std::uniform_real_distribution<double>(0.05, 1.0)(rng);
    const Eigen::Vector4d s = to_state * (u.normalized() * scale);
    const double force = -(K * s)(0);
    EXPECT_LT(2.0 * s.dot(P * cart_pole_derivative(p, s, force)), 0.0) << s.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
  // And the level set is not empty in the (theta, theta_dot) plane.
  EXPECT_GT(lyapunov_radius(region, Eigen::Vector4d::Zero(), 2, 3, 1.0, 0.0), 0.01);
}

}  // namespace
}  // namespace cartpole
