// The closed-form cart-pole: Lagrange's equations of a cart with a pole of arbitrary mass, COM
// offset and inertia (from CartPoleGeometry, i.e. from the same model description as the engine
// plant), integrated with classical RK4 at a fixed step. It is the reference the Bullet plant is
// checked against and the plant the paper itself simulated (eqs. 7-8 for the uniform rod).
//
// With r(θ) the pole COM relative to the pivot, w = a × r = dr/dθ and r⊥ = r − a(a·r):
//   (M + m) ẍ + m (e·w) θ̈ = Q_x + m (e·r⊥) θ̇²
//   m (e·w) ẍ + (J + m|r⊥|²) θ̈ = Q_θ
// where J is the pole inertia about the axis through its COM, Q_x = F + (M+m) g·e + Σ e·f_i and
// Q_θ = τ_joint + m g·w + Σ a·(s_i × f_i) + Σ a·τ_i for point forces f_i at s_i from the pivot.
// Joint damping and Coulomb friction, when the model has them, add −b q̇ and the friction force
// through FrictionalStepper (joint_dynamics.h); without them the step is plain RK4.
#pragma once

#include <optional>

#include "src/model/cart_pole_geometry.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

struct AnalyticPlantConfig {
  double dt = 1e-3;                                      // s
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.8};             // m/s², the paper's g0 = 9.8
};

class AnalyticPlant final : public Plant {
 public:
  AnalyticPlant(const CartPoleGeometry& geometry, const AnalyticPlantConfig& config);
  // Links of the model are addressed by the indices of this description (cart and pole move).
  AnalyticPlant(const ModelDescription& model, const AnalyticPlantConfig& config);

  std::string name() const override { return "analytic"; }
  double dt() const override { return config_.dt; }
  double time() const override { return time_; }
  void set_state(const JointState& state) override;
  JointState state() const override { return state_; }
  void step(const PlantInput& input) override;
  Eigen::Vector2d accelerations(const JointState& state, const PlantInput& input) override;
  JointDynamicsForces joint_dynamics_forces() const override { return joint_forces_; }
  Eigen::Matrix2d mass_matrix(const JointState& state) override;
  Eigen::Isometry3d link_pose(int link) const override;
  double total_energy() const override;
  // The state in (x, ẋ, θ, θ̇) is all there is: the integrator keeps nothing between steps.
  bool can_snapshot() const override { return true; }
  PlantSnapshot snapshot() const override;
  void restore(const PlantSnapshot& snapshot) override;

  const CartPoleGeometry& geometry() const { return geometry_; }

 private:
  Eigen::Vector2d generalized_forces(const JointState& state, const PlantInput& input) const;
  Eigen::Vector2d accelerations_of(const JointState& state, const PlantInput& input) const;
  Eigen::Matrix2d mass_matrix_of(const JointState& state) const;
  // The moving body (cart_link_ or pole_link_) a model link rides on, or the base.
  int body_of(int link) const;
  // A link's frame in the frame of the body it rides on (identity for the body itself).
  Eigen::Isometry3d X_body_link(int link) const;

  CartPoleGeometry geometry_;
  AnalyticPlantConfig config_;
  int cart_link_ = 1;  // link indices used by PointForce/LinkTorque
  int pole_link_ = 2;
  // Its own copy (the ownership rule: what needs the model after construction keeps a copy), for
  // link_pose of base-chain links; empty when built from a geometry alone.
  std::optional<ModelDescription> model_;
  // The model's joint damping and friction (none when built from a geometry alone).
  FrictionalStepper stepper_{JointDynamics{}};
  JointDynamicsForces joint_forces_;
  JointState state_{};
  double time_ = 0.0;
};

}  // namespace cartpole
