#include "src/model/cart_pole_geometry.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

TEST(CartPoleGeometry, PaperTable1PositiveThetaLeansTowardPlusX) {
  const CartPoleGeometry g = CartPoleGeometry::paper_table1();
  const Eigen::Vector3d r = g.r_W_com(0.3);
  EXPECT_NEAR(r.x(), 0.5 * std::sin(0.3), 1e-15);
  EXPECT_NEAR(r.z(), 0.5 * std::cos(0.3), 1e-15);
  EXPECT_NEAR(g.com_distance_from_axis(), 0.5, 1e-15);
  EXPECT_NEAR(g.pole_inertia_about_axis_at_com(), 0.2 / 12.0, 1e-15);
}

TEST(CartPoleGeometry, PoleFrameFollowsCartAndAngle) {
  const CartPoleGeometry g = CartPoleGeometry::paper_table1();
  const Eigen::Isometry3d X = g.X_W_pole(2.0, 0.5 * M_PI);
  const Eigen::Vector3d tip = X * Eigen::Vector3d(0, 0, 1.0);
  EXPECT_NEAR(tip.x(), 3.0, 1e-12);
  EXPECT_NEAR(tip.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace cartpole
