// BulletPlant's implementation, shared by its two sources: bullet_plant.cc (building, stepping,
// state) and bullet_engine_settings.cc (every engine value that changes the physics, applied and
// read back for `check-model`). Private to src/plant/.
#pragma once

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/plant/bullet_plant.h"
#include "src/plant/bullet_direct_step.h"
#include "src/plant/featherstone_layout.h"

namespace cartpole {
namespace bullet_plant_detail {

constexpr int kCartLink = 0;  // multibody link indices
constexpr int kPoleLink = 1;
constexpr int kNumLinks = 2;

// Every engine value that changes the physics, in one place. engine_rows() below lists each with
// Bullet's default, the value used, how it reads back from the live objects, and why.
namespace setting {
constexpr double kLinearDamping = 0.0;             // Bullet: 0.04
constexpr double kAngularDamping = 0.0;            // Bullet: 0.04
constexpr double kMaxCoordinateVelocity = 1e4;     // m/s or rad/s; Bullet: 100
constexpr bool kCanSleep = false;
constexpr bool kHasSelfCollision = false;          // Bullet: true
constexpr bool kUseGyroTerm = true;                // Bullet: true (kept; it is rigid-body physics)
constexpr int kColliderActivationState = DISABLE_DEACTIVATION;  // Bullet: ACTIVE_TAG
constexpr int kColliderFilterGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kColliderFilterMask = 0;             // Bullet: AllFilter; 0 = never paired, no contacts
constexpr int kMaxSubSteps = 0;                    // stepSimulation(dt, 0): exactly one step of dt
constexpr double kLimitMaxImpulse = 1e6;           // N·s or N·m·s per step; Bullet: 100
}  // namespace setting

// Bullet's world, with one addition: after its own RK4 pass over the applied forces (which holds
// them over the step), the plant may replace the step's velocity and position increments with
// those of FrictionalStepper, which evaluates joint damping at every stage and handles stick-slip.
// The rest of Bullet's pipeline (the constraint solver for joint limits, the position update,
// the caches) runs unchanged on the result.
class JointDynamicsWorld final : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

  btMultiBody* replaced_body = nullptr;
  std::optional<bullet::StepReplacement> replacement;

  void solveExternalForces(btContactSolverInfo& solver_info) override {
    btMultiBodyDynamicsWorld::solveExternalForces(solver_info);
    if (!replacement) return;
    btMultiBody& body = *replaced_body;
    // Where btMultiBodyDynamicsWorld's RK4 leaves its position increments (base dofs first).
    btScalar* position_change = const_cast<btScalar*>(body.getVelocityVector()) + 6 +
                                body.getNumDofs() + body.getNumDofs() * body.getNumDofs();
    for (int link = 0; link < kNumLinks; ++link) {
      body.setJointVel(link, replacement->velocity[static_cast<size_t>(link)]);
      position_change[6 + link] = replacement->position_change[static_cast<size_t>(link)];
    }
    replacement.reset();
  }
};

// Numbers as check-model prints them (12 significant digits).
std::string format(double value);
std::string format(bool value);
std::string format(const btVector3& v);

}  // namespace bullet_plant_detail

using bullet_plant_detail::kNumLinks;
using bullet_plant_detail::JointDynamicsWorld;

struct BulletPlant::Impl {
  Impl(const ModelDescription& model_description, const BulletPlantConfig& plant_config);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void build_multibody();
  void apply_engine_settings();
  struct SettingRow {
    EngineSetting setting;
    std::string in_effect;  // read back from the Bullet objects
  };
  std::vector<SettingRow> engine_rows() const;

  void write_state(const JointState& q);
  JointState read_state() const;
  // -1 for links of the fixed base, throws for an index that is not a link of the model.
  int multibody_link(int model_link, const char* what) const;
  Eigen::Isometry3d X_W_link(int multibody_link) const;  // URDF link frame in world
  // Any model link riding on that multibody link (itself or a link welded to it), in world.
  Eigen::Isometry3d X_W_model_link(int model_link, int multibody_link) const;
  void apply_input(const PlantInput& input);
  void apply_gravity();  // as btMultiBodyDynamicsWorld does inside stepSimulation
  Eigen::Vector2d articulated_body_accelerations();
  // Accelerations (ẍ, θ̈) at a state under an input plus generalized forces `extra` on (x, θ);
  // the multibody's own state is restored.
  Eigen::Vector2d accelerations(const JointState& state, const PlantInput& input, const Eigen::Vector2d& extra);
  // The same without the restore: the multibody is left at `state` with the forces applied (the
  // caller writes its state back once, after all its evaluations).
  Eigen::Vector2d accelerations_at(const JointState& state, const PlantInput& input, const Eigen::Vector2d& extra);
  void step_with_joint_dynamics(const PlantInput& input);
  void update_collider_transforms();
  // One step of dt, either through the world (stepSimulation) or, when nothing but the multibody's
  // own integration can happen in it, directly (src/plant/bullet_direct_step.h). `replacement`:
  // see JointDynamicsWorld.
  void world_step(const std::optional<bullet::StepReplacement>& replacement);

  const ModelDescription model;
  BulletPlantConfig config;
  FeatherstoneLayout layout;
  std::array<Eigen::Isometry3d, kNumLinks> X_LB;  // Bullet body frame in the URDF link frame
  std::array<Eigen::Vector3d, kNumLinks> com0_W;  // link COMs at x = theta = 0 (potential zero)

  // Declaration order = reverse destruction order: the world goes before what it points to.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btEmptyShape> collider_shape;
  std::unique_ptr<btMultiBody> multibody;
  std::array<std::unique_ptr<btMultiBodyLinkCollider>, kNumLinks> colliders;
  std::unique_ptr<btMultiBodyJointLimitConstraint> track_limit;  // null for an unbounded rail
  std::unique_ptr<btMultiBodyJointLimitConstraint> pole_limit;   // null for a continuous joint
  // Semi-implicit Euler: Coulomb friction as Bullet's velocity motor (target 0, impulse bounded by
  // friction·dt), solved with the limits; null for a joint without friction.
  std::array<std::unique_ptr<btMultiBodyJointMotor>, kNumLinks> friction_motors;
  std::unique_ptr<JointDynamicsWorld> world;

  JointDynamics dynamics;
  FrictionalStepper stepper{JointDynamics{}};
  JointDynamicsForces joint_forces;

  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  btAlignedObjectArray<btQuaternion> scratch_world_to_local;
  btAlignedObjectArray<btVector3> scratch_local_origin;
  bullet::DirectStepScratch direct_scratch;

  // No multibody constraint (no joint limit, no friction motor), no typed constraint and no joint
  // feedback: the world's pipeline has nothing to do but the multibody's integration, which
  // world_step() then performs itself (bullet_direct_step.h), for either integrator.
  bool direct = false;

  double time = 0.0;
  int last_substeps = -1;  // what the last stepSimulation call returned; -1 before the first
};

}  // namespace cartpole
