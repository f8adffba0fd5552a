#include "cartpole/controllers/baselines/cart_pole_linear_model.h"

#include <Eigen/LU>

namespace cartpole {

LinearCartPole linearize_upright(const NominalCartPole& p) {
  const double M = p.cart_mass, m = p.pole_mass, l = p.pole_com_distance;
  Eigen::Matrix2d mass;
  mass << M + m, m * l,
          m * l, p.pole_inertia_com + m * l * l;
  const Eigen::Matrix2d inverse = mass.inverse();
  // [x_ddot; theta_ddot] = inverse * ([0; m g l] theta + [1; 0] F)
  const Eigen::Vector2d per_theta = inverse * Eigen::Vector2d(0.0, m * p.gravity * l);
  const Eigen::Vector2d per_force = inverse * Eigen::Vector2d(1.0, 0.0);
  LinearCartPole linear;
  linear.A << 0, 1, 0, 0,
              0, 0, per_theta[0], 0,
              0, 0, 0, 1,
              0, 0, per_theta[1], 0;
  linear.B << 0, per_force[0], 0, per_force[1];
  return linear;
}

}  // namespace cartpole
