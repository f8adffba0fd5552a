#include "cartpole/controllers/baselines/cart_pole_linear_model.h"

#include <Eigen/LU>

#include "cartpole/controllers/config_field.h"

namespace cartpole {

void validate_nominal(const NominalCartPole& p) {
  require_non_negative("cart_mass", p.cart_mass, "kg");
  require_positive("pole_mass", p.pole_mass, "kg");
  require_positive("pole_com_distance", p.pole_com_distance, "m");
  require_non_negative("pole_inertia_com", p.pole_inertia_com, "kg m^2");
  require_non_negative("gravity", p.gravity, "m/s^2");
  // det [M+m, m l; m l, I + m l^2] = M (I + m l^2) + m I: zero only for a massless cart carrying a
  // point-mass pole, which no force can accelerate consistently.
  if (!(p.cart_mass > 0.0 || p.pole_inertia_com > 0.0)) {
    throw_field_error("cart_mass", "a massless nominal cart (0 kg) with a point-mass nominal pole "
                                   "(pole_inertia_com = 0) has a singular mass matrix: give one of them a value > 0");
  }
}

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
