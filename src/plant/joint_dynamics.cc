#include "cartpole/plant/joint_dynamics.h"

#include <algorithm>
#include <cmath>

namespace cartpole {
namespace {

// More events than this in one step (chattering at a stick boundary) end the step as it stands.
constexpr int kMaxEventsPerStep = 8;
constexpr int kMaxLocatingIterations = 60;
// The crossing is located to this fraction of the remaining step.
constexpr double kLocatingTolerance = 1e-13;

using Vec4 = Eigen::Vector4d;  // (x, θ, ẋ, θ̇)

Vec4 to_vector(const JointState& q) { return {q.x, q.theta, q.x_dot, q.theta_dot}; }
JointState to_state(const Vec4& s) { return JointState{s[0], s[2], s[1], s[3]}; }
int sign_of(double v) { return v > 0.0 ? 1 : v < 0.0 ? -1 : 0; }

}  // namespace

JointDynamics joint_dynamics_of(const ModelDescription& model) {
  JointDynamics d;
  const Joint& cart = model.cart_joint_description();
  const Joint& pole = model.pole_joint_description();
  d.damping = {cart.damping, pole.damping};
  d.friction = {cart.friction, pole.friction};
  return d;
}

Eigen::Vector4d FrictionalStepper::derivative(const Vec4& s, const Mode& mode,
                                              const AccelerationFunction& accelerations,
                                              Eigen::Vector2d* holding) const {
  const JointState q = to_state(s);
  const Eigen::Vector2d v(s[2], s[3]);
  Eigen::Vector2d extra = -dynamics_.damping.cwiseProduct(v);
  for (int j = 0; j < 2; ++j) extra[j] -= dynamics_.friction[j] * mode[static_cast<size_t>(j)];
  Eigen::Vector2d a = accelerations(q, extra);
  Eigen::Vector2d lambda = Eigen::Vector2d::Zero();
  const bool stuck0 = mode[0] == 0, stuck1 = mode[1] == 0;
  if (stuck0 || stuck1) {
    // Columns of M⁻¹ from the affine dependence on the generalized force.
    Eigen::Matrix2d inverse_mass;
    for (int j = 0; j < 2; ++j) {
      inverse_mass.col(j) = accelerations(q, extra + Eigen::Vector2d::Unit(j)) - a;
    }
    if (stuck0 && stuck1) {
      lambda = -inverse_mass.partialPivLu().solve(a);
      a.setZero();
    } else {
      const int j = stuck0 ? 0 : 1;
      lambda[j] = -a[j] / inverse_mass(j, j);
      a += lambda[j] * inverse_mass.col(j);
      a[j] = 0.0;
    }
  }
  if (holding) *holding = lambda;
  return Vec4(mode[0] == 0 ? 0.0 : s[2], mode[1] == 0 ? 0.0 : s[3], a[0], a[1]);
}

Eigen::Vector4d FrictionalStepper::rk4(const Vec4& s0, double h, const Mode& mode,
                                       const AccelerationFunction& accelerations) const {
  const Vec4 k1 = derivative(s0, mode, accelerations, nullptr);
  const Vec4 k2 = derivative(s0 + 0.5 * h * k1, mode, accelerations, nullptr);
  const Vec4 k3 = derivative(s0 + 0.5 * h * k2, mode, accelerations, nullptr);
  const Vec4 k4 = derivative(s0 + h * k3, mode, accelerations, nullptr);
  return s0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

FrictionalStepper::Mode FrictionalStepper::decide_mode(const JointState& state,
                                                       const AccelerationFunction& accelerations) const {
  const Eigen::Vector2d v(state.x_dot, state.theta_dot);
  Mode mode{sign_of(v[0]), sign_of(v[1])};
  // A joint at rest without friction moves freely: its friction term is zero whatever the mode.
  for (int j = 0; j < 2; ++j) {
    if (mode[static_cast<size_t>(j)] == 0 && dynamics_.friction[j] == 0.0) mode[static_cast<size_t>(j)] = 1;
  }
  // Joints at rest stick unless holding them takes more than their friction; release the worst
  // offender and look again (two joints: at most two rounds).
  for (int round = 0; round < 2; ++round) {
    if (mode[0] != 0 && mode[1] != 0) break;
    Eigen::Vector2d lambda;
    derivative(to_vector(state), mode, accelerations, &lambda);
    int worst = -1;
    double worst_excess = 1.0;
    for (int j = 0; j < 2; ++j) {
      if (mode[static_cast<size_t>(j)] != 0) continue;
      const double excess = std::abs(lambda[j]) / dynamics_.friction[j];
      if (excess > worst_excess) {
        worst_excess = excess;
        worst = j;
      }
    }
    if (worst < 0) break;
    // Friction would have to push with λ; the joint moves against it.
    mode[static_cast<size_t>(worst)] = lambda[worst] > 0.0 ? -1 : 1;
  }
  return mode;
}

JointDynamicsForces FrictionalStepper::step(JointState& state, double h,
                                            const AccelerationFunction& accelerations) const {
  Vec4 s = to_vector(state);
  double remaining = h;
  for (int events = 0; remaining > 0.0; ++events) {
    const Mode mode = decide_mode(to_state(s), accelerations);
    const Vec4 full = rk4(s, remaining, mode, accelerations);
    // The first slipping joint whose velocity would reverse inside the rest of the step.
    int crossing = -1;
    double crossing_time = remaining;
    for (int j = 0; j < 2; ++j) {
      const int direction = mode[static_cast<size_t>(j)];
      if (direction == 0 || dynamics_.friction[j] == 0.0 || direction * full[2 + j] >= 0.0) continue;
      // Regula falsi (Illinois) on the velocity along the slip direction: positive at 0.
      double t0 = 0.0, f0 = direction * s[2 + j];
      double t1 = remaining, f1 = direction * full[2 + j];
      if (!(f0 > 0.0)) continue;  // starting at rest: it moves off in `direction`, no crossing
      int side = 0;
      for (int iteration = 0; iteration < kMaxLocatingIterations &&
                              t1 - t0 > kLocatingTolerance * remaining; ++iteration) {
        const double t = t1 - f1 * (t1 - t0) / (f1 - f0);
        const double f = direction * rk4(s, t, mode, accelerations)[2 + j];
        if (f > 0.0) {
          t0 = t, f0 = f;
          if (side == -1) f1 *= 0.5;
          side = -1;
        } else {
          t1 = t, f1 = f;
          if (side == 1) f0 *= 0.5;
          side = 1;
        }
      }
      if (t1 < crossing_time) {
        crossing_time = t1;
        crossing = j;
      }
    }
    if (crossing < 0 || events >= kMaxEventsPerStep) {
      s = full;
      break;
    }
    s = rk4(s, crossing_time, mode, accelerations);
    s[2 + crossing] = 0.0;  // at the crossing: now stuck or reversing, decided next round
    remaining -= crossing_time;
  }
  state = to_state(s);
  return forces_at(state, accelerations);
}

JointDynamicsForces FrictionalStepper::forces_at(const JointState& state,
                                                 const AccelerationFunction& accelerations) const {
  JointDynamicsForces forces;
  const Eigen::Vector2d v(state.x_dot, state.theta_dot);
  forces.damping = -dynamics_.damping.cwiseProduct(v);
  if ((dynamics_.friction.array() == 0.0).all()) return forces;
  const Mode mode = decide_mode(state, accelerations);
  // The holding force matters only for a stuck joint (a slipping one gets -f·direction): no
  // evaluation of the dynamics when both slip.
  Eigen::Vector2d lambda = Eigen::Vector2d::Zero();
  if (mode[0] == 0 || mode[1] == 0) derivative(to_vector(state), mode, accelerations, &lambda);
  for (int j = 0; j < 2; ++j) {
    const int m = mode[static_cast<size_t>(j)];
    forces.stuck[static_cast<size_t>(j)] = m == 0;
    forces.friction[j] = m == 0 ? lambda[j] : dynamics_.friction[j] == 0.0 ? 0.0 : -dynamics_.friction[j] * m;
  }
  return forces;
}

}  // namespace cartpole
