// The true plant: the model's cart-pole as a Bullet btMultiBody (Featherstone's articulated-body
// algorithm, double precision) in a btMultiBodyDynamicsWorld. Fixed base = the model's base link
// (and the links welded to it), link 0 = cart (prismatic), link 1 = pole (revolute). The joint
// coordinates are the model's: theta is positive about the URDF pole axis. Joint limits (a finite
// track, a revolute pole joint's limits) are enforced by btMultiBodyJointLimitConstraint.
//
// No Bullet header is included here (pimpl): the rest of the project sees Eigen types only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

enum class BulletIntegrator {
  semi_implicit,  // Bullet's default: semi-implicit Euler, first order
  rk4,            // btMultiBody::useRK4Integration(true): classical RK4 on the joint coordinates
};

struct BulletPlantConfig {
  double dt = 1e-3;                              // s, physics step, in [1e-9, 1]
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.8};     // m/s², the paper's g0 = 9.8
  BulletIntegrator integrator = BulletIntegrator::semi_implicit;
  // With no constraint that could act (no joint limit, no friction motor), step the multibody with
  // Bullet's own RK4 or semi-implicit sequence directly instead of through stepSimulation's whole
  // pipeline (collision detection, islands, an empty solve): bit-identical, faster
  // (bench/plant_step_bench). False forces the world pipeline (tests compare the two). Not a
  // scenario key.
  bool direct_stepping = true;
};

// Throws cartpole::Error naming the field, the expected domain and the value found.
void validate(const BulletPlantConfig& config);

std::string to_string(BulletIntegrator integrator);

// One engine default that this plant sets explicitly, for `cartpole check-model` and for tests.
struct EngineSetting {
  std::string name;            // e.g. "multibody.linear_damping"
  std::string bullet_default;  // what Bullet would use if left alone
  std::string value_used;      // what this plant uses
  std::string why;
};

class BulletPlant final : public Plant {
 public:
  // Keeps its own copy of the model (for poses of the base links and input link indices).
  // Throws cartpole::Error for an invalid config or a model the multibody cannot represent.
  BulletPlant(const ModelDescription& model, const BulletPlantConfig& config);
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  std::string name() const override;
  double dt() const override;
  double time() const override;
  void set_state(const JointState& state) override;
  JointState state() const override;
  // Applies the input (re-added every step: Bullet clears applied forces after each step) and
  // advances by exactly dt with stepSimulation(dt, 0). Forces are held constant in the world
  // frame over the step; link-frame forces are resolved at the start of the step.
  void step(const PlantInput& input) override;
  // Articulated-body accelerations at a state, the plant's own state left untouched. Joint-limit
  // constraints act only inside step(): these are the unconstrained accelerations.
  Eigen::Vector2d accelerations(const JointState& state, const PlantInput& input) override;
  JointDynamicsForces joint_dynamics_forces() const override;
  Eigen::Matrix2d mass_matrix(const JointState& state) override;
  Eigen::Isometry3d link_pose(int link) const override;
  // From Bullet's link velocities and COM positions (not from the closed-form equations).
  double total_energy() const override;
  double velocity_limit() const override;
  // The joints' raw positions and velocities (cart, pole), the clock and the joint forces: the
  // multibody's whole state here (its colliders never touch, and no constraint row keeps an
  // impulse from one step to the next). Tested bit for bit against uninterrupted runs.
  bool can_snapshot() const override { return true; }
  PlantSnapshot snapshot() const override;
  void restore(const PlantSnapshot& snapshot) override;

  // Every engine default this plant sets explicitly, with the value it uses and why (printed by
  // `cartpole check-model`).
  std::vector<EngineSetting> engine_settings() const;
  // The same settings read back from the live Bullet objects (value_used = what Bullet reports now).
  // "world.step_size" and "world.substeps_per_step" are known only after the first step.
  std::vector<EngineSetting> engine_settings_in_effect() const;
  // True when the rail is finite and a joint-limit constraint holds the cart.
  bool has_track_limits() const;
  // True when the pole joint is revolute with limits, held by a joint-limit constraint. (The
  // closed-form plant enforces no limits: compare the two only away from them.)
  bool has_pole_limits() const;
  // True when step() bypasses the world's pipeline (BulletPlantConfig.direct_stepping and no
  // constraint that could act); an end stop or a semi-implicit friction motor keeps the world.
  bool steps_directly() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cartpole
