// Joint damping and Coulomb friction of the cart and pole joints, in the plant's coordinates
// (x, θ), and the step integrator both plants use for them: classical RK4 with the damping force
// −b·q̇ evaluated at every stage, the friction force −f·sgn(q̇) held at its sign between events,
// and stick–slip handled exactly as events: a velocity that would cross zero inside a step is
// stopped at the crossing (located by regula falsi to ~1e-13 of the step); there the joint sticks
// if the force friction must supply to hold it is at most f, and otherwise slips the other way.
// A stuck joint has q̈ = 0 (the holding force solved from the dynamics at every stage).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>

#include "cartpole/core/signals.h"
#include "cartpole/model/model_description.h"

namespace cartpole {

struct JointDynamics {
  Eigen::Vector2d damping = Eigen::Vector2d::Zero();   // cart N·s/m, pole N·m·s/rad
  Eigen::Vector2d friction = Eigen::Vector2d::Zero();  // cart N, pole N·m (Coulomb, >= 0)
  bool any() const { return (damping.array() != 0.0).any() || (friction.array() != 0.0).any(); }
};

// The cart and pole joints' <dynamics> (after model_overrides).
JointDynamics joint_dynamics_of(const ModelDescription& model);

// The joint forces at a state, for telemetry: generalized forces on x (N) and θ (N·m).
struct JointDynamicsForces {
  Eigen::Vector2d damping = Eigen::Vector2d::Zero();
  Eigen::Vector2d friction = Eigen::Vector2d::Zero();
  std::array<bool, 2> stuck{false, false};
};

// The unconstrained accelerations (ẍ, θ̈) at a state with `extra` added to the generalized forces
// (the plant's own inputs held over the step). Affine in `extra`, as rigid-body dynamics are.
using AccelerationFunction =
    std::function<Eigen::Vector2d(const JointState& state, const Eigen::Vector2d& extra)>;

class FrictionalStepper {
 public:
  explicit FrictionalStepper(const JointDynamics& dynamics) : dynamics_(dynamics) {}

  // Advances `state` by h. Returns the joint forces at the new state.
  JointDynamicsForces step(JointState& state, double h, const AccelerationFunction& accelerations) const;
  // The joint forces at a state (stuck joints: the holding force friction supplies).
  JointDynamicsForces forces_at(const JointState& state, const AccelerationFunction& accelerations) const;

  const JointDynamics& dynamics() const { return dynamics_; }

 private:
  // Per joint: +1 / -1 slipping in that direction (friction −f·direction), 0 stuck.
  using Mode = std::array<int, 2>;
  Mode decide_mode(const JointState& state, const AccelerationFunction& accelerations) const;
  Eigen::Vector4d derivative(const Eigen::Vector4d& s, const Mode& mode,
                             const AccelerationFunction& accelerations, Eigen::Vector2d* holding) const;
  Eigen::Vector4d rk4(const Eigen::Vector4d& s, double h, const Mode& mode,
                      const AccelerationFunction& accelerations) const;

  JointDynamics dynamics_;
};

}  // namespace cartpole
