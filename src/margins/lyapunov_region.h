// The LQR's Lyapunov estimate of its region of attraction: V(s) = s^T P s with P its Riccati
// solution, and the largest level c such that V-dot < 0 on {0 < V <= c} along the nonlinear
// closed loop of the plant (the cart-pole's full equations from NominalCartPole, F = -K s clamped
// to the force limit). Found by sampling densely: `directions` unit directions (deterministic) of
// the P-metric, along each the first radius where V-dot >= 0 on a fine geometric grid; c is the
// least V there. It is an estimate (sampled, continuous time, no delay or sensor models).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"

namespace cartpole {

struct LyapunovRegion {
  Eigen::Matrix4d P;
  double level = 0.0;  // c
  int directions = 0;
  int radii = 0;
};

// dS/dt of the cart-pole's nonlinear equations at state s under force F.
Eigen::Vector4d cart_pole_derivative(const NominalCartPole& plant, const Eigen::Vector4d& s, double force);

LyapunovRegion lyapunov_region(const NominalCartPole& plant, const Eigen::Matrix4d& P, const std::array<double, 4>& gain,
                               double force_limit, int directions = 20000, int radii = 400);

// The boundary of {V <= c} in the plane of state components a and b through `base` (the other
// components fixed), along each direction angle (rad; unit vector (cos, sin) scaled by extents):
// the radius (in those units) where V reaches c, or 0 when base itself is outside.
double lyapunov_radius(const LyapunovRegion& region, const Eigen::Vector4d& base, int a, int b, double da, double db);

}  // namespace cartpole
