// The cart-pole linearized about upright, from a controller's nominal parameters: in a scenario
// they come from the scenario's model unless controller.nominal sets others on purpose (the
// model-mismatch experiment; src/scenario/controller_nominal.h, docs/models.md).
// State s = [x, x_dot, theta, theta_dot], input F along +x, theta positive when the pole leans toward +x. From the Lagrangian of a cart and a pole
// whose COM is l from the pivot, with inertia I about its COM:
//   [M+m, m l; m l, I + m l^2] [x_ddot; theta_ddot] = [F; m g l theta]  (at theta = 0)
// For the uniform rod (I = m l^2/3) this is the paper's eq. (8) linearized:
// theta_ddot = ((M+m) g theta - F) / D with D = (4/3) l (M+m) - m l.
// Any model's linearization about upright has this form (nominal_from_model() maps it exactly):
// l is then the lever M12/m, I the rest of M22, g the gravity stiffness per m l.
#pragma once

#include <Eigen/Core>

namespace cartpole {

struct NominalCartPole {
  double cart_mass = 0.5;          // M, kg (Table 1)
  double pole_mass = 0.2;          // m, kg
  double pole_com_distance = 0.5;  // l, m, pivot to pole COM (the half-length of the rod)
  double pole_inertia_com = 0.2 * 1.0 * 1.0 / 12.0;  // I, kg m^2, about the COM: m (2l)^2 / 12
  double gravity = 9.8;            // g0, m/s^2
};

struct LinearCartPole {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

// Throws cartpole::Error "controller.<field>: ..." for a nominal that is not a physical cart-pole:
// cart_mass >= 0, pole_mass > 0, pole_com_distance > 0, pole_inertia_com >= 0, gravity >= 0, all
// finite, and a regular mass matrix (a massless cart needs a pole inertia > 0).
void validate_nominal(const NominalCartPole& nominal);

LinearCartPole linearize_upright(const NominalCartPole& nominal);

}  // namespace cartpole
