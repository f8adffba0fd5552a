#include "controllers/pct_rbfn/rbf_network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

Eigen::MatrixXd canonical_centres() {
  Eigen::MatrixXd c(5, 2);
  c << -1, -1, -0.5, -0.5, 0, 0, 0.5, 0.5, 1, 1;
  return c;
}

// Eq. (1) with the minus sign, by hand at z = (0.2, 0), b = 1: ||z - c_j||^2 for c = -1 ... 1 is
// 1.2^2 + 1 = 2.44, 0.7^2 + 0.25 = 0.74, 0.04, 0.3^2 + 0.25 = 0.34, 0.8^2 + 1 = 1.64.
TEST(RbfNetwork, MatchesHandComputedGaussians) {
  const RbfNetwork network(canonical_centres(), 1.0);
  const Eigen::VectorXd h = network.activations(Eigen::Vector2d(0.2, 0.0));
  ASSERT_EQ(h.size(), 5);
  EXPECT_NEAR(h[0], std::exp(-2.44 / 2.0), 1e-15);
  EXPECT_NEAR(h[1], std::exp(-0.74 / 2.0), 1e-15);
  EXPECT_NEAR(h[2], std::exp(-0.04 / 2.0), 1e-15);
  EXPECT_NEAR(h[3], std::exp(-0.34 / 2.0), 1e-15);
  EXPECT_NEAR(h[4], std::exp(-1.64 / 2.0), 1e-15);
  // controller.md: with T_hat_j = 1, g_hat(0) = sum h_j ~ 3.25.
  EXPECT_NEAR(h.sum(), 3.2502, 1e-4);
  // Every activation lies in (0, 1], equal to 1 exactly at its centre.
  EXPECT_EQ(network.activations(Eigen::Vector2d(0.5, 0.5))[3], 1.0);
}

TEST(RbfNetwork, WidthScalesTheExponent) {
  // b = 0.5: exp(-d^2 / (2 * 0.25)) = exp(-2 d^2).
  const RbfNetwork network(canonical_centres(), 0.5);
  const Eigen::VectorXd h = network.activations(Eigen::Vector2d(0.2, 0.0));
  EXPECT_NEAR(h[2], std::exp(-2.0 * 0.04), 1e-15);
  EXPECT_NEAR(h[0], std::exp(-2.0 * 2.44), 1e-15);
}

TEST(RbfNetwork, WorksInOneAndThreeDimensions) {
  Eigen::MatrixXd c1(2, 1);
  c1 << 0.0, 2.0;
  EXPECT_NEAR(RbfNetwork(c1, 2.0).activations(Eigen::VectorXd::Constant(1, 1.0))[1],
              std::exp(-1.0 / 8.0), 1e-15);
  Eigen::MatrixXd c3(1, 3);
  c3 << 1.0, 2.0, 3.0;
  EXPECT_NEAR(RbfNetwork(c3, 1.0).activations(Eigen::Vector3d(0.0, 0.0, 0.0))[0], std::exp(-14.0 / 2.0),
              1e-15);
}

TEST(RbfNetwork, RejectsBadWidthAndCentres) {
  EXPECT_THROW(RbfNetwork(canonical_centres(), 0.0), Error);
  EXPECT_THROW(RbfNetwork(canonical_centres(), -1.0), Error);
  EXPECT_THROW(RbfNetwork(canonical_centres(), std::nan("")), Error);
  EXPECT_THROW(RbfNetwork(Eigen::MatrixXd(0, 2), 1.0), Error);
  Eigen::MatrixXd bad = canonical_centres();
  bad(2, 1) = std::nan("");
  EXPECT_THROW(RbfNetwork(bad, 1.0), Error);
}

}  // namespace
}  // namespace cartpole
