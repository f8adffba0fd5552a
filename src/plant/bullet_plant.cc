#include "src/plant/bullet_plant.h"
#include "cartpole/plant/engine_registry.h"
#include "src/plant/bullet_plant_impl.h"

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
#include <optional>
#include <cmath>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "src/plant/bullet_conversions.h"
#include "src/plant/bullet_direct_step.h"
#include "src/plant/featherstone_layout.h"

namespace cartpole {

using bullet::to_bullet;
using bullet::to_eigen;
using namespace bullet_plant_detail;

void validate(const BulletPlantConfig& config) {
  if (!std::isfinite(config.dt) || config.dt < kMinPhysicsStep || config.dt > kMaxPhysicsStep) {
    throw Error("BulletPlantConfig.dt: expected a finite physics step in [1e-9, 1] s, got " +
                format(config.dt));
  }
  if (!config.gravity_W.allFinite()) {
    throw Error("BulletPlantConfig.gravity_W: expected finite m/s² components, got " +
                format(to_bullet(config.gravity_W)));
  }
  if (config.integrator != BulletIntegrator::semi_implicit && config.integrator != BulletIntegrator::rk4) {
    throw Error("BulletPlantConfig.integrator: expected semi_implicit or rk4, got value " +
                std::to_string(static_cast<int>(config.integrator)));
  }
}

std::string to_string(BulletIntegrator integrator) {
  return integrator == BulletIntegrator::rk4 ? "rk4" : "semi_implicit";
}


BulletPlant::Impl::Impl(const ModelDescription& model_description, const BulletPlantConfig& plant_config)
    : model(model_description),
      config(plant_config),
      dynamics(joint_dynamics_of(model_description)),
      stepper(dynamics) {
  validate(config);
  layout = featherstone_layout(model);
  X_LB = {layout.cart.X_LB, layout.pole.X_LB};
  build_multibody();
  apply_engine_settings();
  direct = config.direct_stepping && world->getNumMultiBodyConstraints() == 0 &&
           world->getNumConstraints() == 0 && !multibody->internalNeedsJointFeedback();
  write_state(JointState{});  // potential energy is zero upright, at x = 0
  for (int link = 0; link < kNumLinks; ++link) {
    com0_W[static_cast<size_t>(link)] = to_eigen(multibody->localPosToWorld(link, btVector3(0, 0, 0)));
  }
}

BulletPlant::Impl::~Impl() {
  if (track_limit) world->removeMultiBodyConstraint(track_limit.get());
  if (pole_limit) world->removeMultiBodyConstraint(pole_limit.get());
  for (auto& motor : friction_motors) {
    if (motor) world->removeMultiBodyConstraint(motor.get());
  }
  for (auto& collider : colliders) world->removeCollisionObject(collider.get());
  world->removeMultiBody(multibody.get());
}

void BulletPlant::Impl::build_multibody() {
  // The colliders never pair (filter mask 0), so no contact manifold or collision algorithm is
  // ever made: small pools instead of Bullet's default 4096 of each (megabytes allocated and
  // cleared per plant, i.e. per campaign run). Bullet falls back to the heap past a pool's size.
  btDefaultCollisionConstructionInfo collision_info;
  collision_info.m_defaultMaxPersistentManifoldPoolSize = 16;
  collision_info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
  collision_configuration = std::make_unique<btDefaultCollisionConfiguration>(collision_info);
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_configuration.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<JointDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                               collision_configuration.get());

  // Fixed base: the model's base link, whose frame is the world frame. Its mass plays no role.
  multibody = std::make_unique<btMultiBody>(kNumLinks, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true,
                                            setting::kCanSleep);
  multibody->setBasePos(btVector3(0, 0, 0));
  multibody->setWorldToBaseRot(btQuaternion::getIdentity());
  const FeatherstoneLink& cart = layout.cart;
  multibody->setupPrismatic(kCartLink, cart.mass, to_bullet(cart.principal_inertia), /*parent=*/-1,
                            to_bullet(cart.rot_parent_to_this), to_bullet(cart.joint_axis_B),
                            to_bullet(cart.parent_com_to_pivot), to_bullet(cart.pivot_to_com_B),
                            /*disableParentCollision=*/true);
  const FeatherstoneLink& pole = layout.pole;
  multibody->setupRevolute(kPoleLink, pole.mass, to_bullet(pole.principal_inertia), kCartLink,
                           to_bullet(pole.rot_parent_to_this), to_bullet(pole.joint_axis_B),
                           to_bullet(pole.parent_com_to_pivot), to_bullet(pole.pivot_to_com_B),
                           /*disableParentCollision=*/true);
  multibody->finalizeMultiDof();
  world->addMultiBody(multibody.get());

  // Bullet solves a multibody constraint only on links that have colliders (it finds the
  // constraint's simulation island through them); the colliders have no shape and a filter mask
  // that never pairs them, so they cannot generate contacts.
  collider_shape = std::make_unique<btEmptyShape>();
  for (int link = 0; link < kNumLinks; ++link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), link);
    collider->setCollisionShape(collider_shape.get());
    world->addCollisionObject(collider.get(), setting::kColliderFilterGroup, setting::kColliderFilterMask);
    multibody->getLink(link).m_collider = collider.get();
    colliders[static_cast<size_t>(link)] = std::move(collider);
  }
  update_collider_transforms();

  if (layout.track_limits) {
    track_limit = std::make_unique<btMultiBodyJointLimitConstraint>(
        multibody.get(), kCartLink, layout.track_limits->lower, layout.track_limits->upper);
    world->addMultiBodyConstraint(track_limit.get());
  }
  if (layout.pole_limits) {
    pole_limit = std::make_unique<btMultiBodyJointLimitConstraint>(
        multibody.get(), kPoleLink, layout.pole_limits->lower, layout.pole_limits->upper);
    world->addMultiBodyConstraint(pole_limit.get());
  }
  if (config.integrator == BulletIntegrator::semi_implicit) {
    for (int link = 0; link < kNumLinks; ++link) {
      const double friction = dynamics.friction[link];
      if (friction == 0.0) continue;
      auto motor = std::make_unique<btMultiBodyJointMotor>(multibody.get(), link, 0.0, friction * config.dt);
      world->addMultiBodyConstraint(motor.get());
      friction_motors[static_cast<size_t>(link)] = std::move(motor);
    }
  }
}


// Bullet stores the URDF joint angle q; the plant's state is θ from upright (the model's
// PoleAngleConvention: q = upright + sign·θ, exact for the paper's model where it is q = θ).
void BulletPlant::Impl::write_state(const JointState& q) {
  multibody->setJointPos(kCartLink, q.x);
  multibody->setJointVel(kCartLink, q.x_dot);
  multibody->setJointPos(kPoleLink, model.pole_angle.joint_angle(q.theta));
  multibody->setJointVel(kPoleLink, model.pole_angle.theta_sign * q.theta_dot);
}

JointState BulletPlant::Impl::read_state() const {
  return JointState{multibody->getJointPos(kCartLink), multibody->getJointVel(kCartLink),
                    model.pole_angle.theta(multibody->getJointPos(kPoleLink)),
                    model.pole_angle.theta_sign * multibody->getJointVel(kPoleLink)};
}

int BulletPlant::Impl::multibody_link(int model_link, const char* what) const {
  if (model_link < 0 || static_cast<size_t>(model_link) >= model.links.size()) {
    throw Error(std::string(what) + ": link index " + std::to_string(model_link) +
                " is not a link of model '" + model.name + "' (it has " +
                std::to_string(model.links.size()) + " links)");
  }
  const int body = model.body_of_link(model_link);
  if (body == model.cart_link) return kCartLink;
  if (body == model.pole_link) return kPoleLink;
  return -1;
}

Eigen::Isometry3d BulletPlant::Impl::X_W_model_link(int model_link, int multibody_link) const {
  const Eigen::Isometry3d X_W_body = X_W_link(multibody_link);
  const int body = multibody_link == kCartLink ? model.cart_link : model.pole_link;
  if (model_link == body) return X_W_body;
  // A link welded to the cart or pole: a constant offset from it.
  return X_W_body * link_pose_at_joint_positions(model, body, 0.0, 0.0).inverse() *
         link_pose_at_joint_positions(model, model_link, 0.0, 0.0);
}

Eigen::Isometry3d BulletPlant::Impl::X_W_link(int link) const {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = to_eigen(multibody->localFrameToWorld(link, btMatrix3x3::getIdentity()));
  X_WB.translation() = to_eigen(multibody->localPosToWorld(link, btVector3(0, 0, 0)));
  return X_WB * X_LB[static_cast<size_t>(link)].inverse();
}

void BulletPlant::Impl::apply_input(const PlantInput& input) {
  multibody->addJointTorque(kCartLink, input.cart_force);  // generalized force on the prismatic joint
  multibody->addJointTorque(kPoleLink, model.pole_angle.theta_sign * input.pole_joint_torque);
  for (const PointForce& point_force : input.point_forces) {
    const int link = multibody_link(point_force.link, "PlantInput.point_forces");
    if (link < 0) continue;  // on the fixed base: the world takes it
    const Eigen::Isometry3d X_WL = X_W_model_link(point_force.link, link);
    const Eigen::Vector3d f_W =
        point_force.force_frame == Frame::world ? point_force.force : X_WL.linear() * point_force.force;
    const Eigen::Vector3d p_W =
        point_force.point_frame == Frame::world ? point_force.point : X_WL * point_force.point;
    // Bullet applies link forces at the COM: move the force there and add its moment.
    const Eigen::Vector3d com_W = to_eigen(multibody->localPosToWorld(link, btVector3(0, 0, 0)));
    multibody->addLinkForce(link, to_bullet(f_W));
    multibody->addLinkTorque(link, to_bullet((p_W - com_W).cross(f_W)));
  }
  for (const LinkTorque& link_torque : input.link_torques) {
    const int link = multibody_link(link_torque.link, "PlantInput.link_torques");
    if (link < 0) continue;
    const Eigen::Vector3d t_W = link_torque.frame == Frame::world
                                    ? link_torque.torque
                                    : X_W_model_link(link_torque.link, link).linear() * link_torque.torque;
    multibody->addLinkTorque(link, to_bullet(t_W));
  }
}

void BulletPlant::Impl::apply_gravity() {
  for (int link = 0; link < kNumLinks; ++link) {
    multibody->addLinkForce(link, world->getGravity() * multibody->getLinkMass(link));
  }
}

Eigen::Vector2d BulletPlant::Impl::articulated_body_accelerations() {
  // dt = 0: accelerations only, velocities untouched. The joint accelerations land in
  // scratch_r[numDofs + 6 + dof], where Bullet's own RK4 (btMultiBodyDynamicsWorld) reads them.
  multibody->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m,
                                                                  /*isConstraintPass=*/false,
                                                                  /*jointFeedbackInWorldSpace=*/false,
                                                                  /*jointFeedbackInJointFrame=*/false);
  const int joint_accelerations = multibody->getNumDofs() + 6;
  return {scratch_r[joint_accelerations + kCartLink], scratch_r[joint_accelerations + kPoleLink]};
}

Eigen::Vector2d BulletPlant::Impl::accelerations(const JointState& state, const PlantInput& input,
                                                 const Eigen::Vector2d& extra) {
  const JointState saved = read_state();
  const Eigen::Vector2d acceleration = accelerations_at(state, input, extra);
  multibody->clearForcesAndTorques();
  write_state(saved);
  return acceleration;
}

Eigen::Vector2d BulletPlant::Impl::accelerations_at(const JointState& state, const PlantInput& input,
                                                    const Eigen::Vector2d& extra) {
  multibody->clearForcesAndTorques();
  write_state(state);
  apply_gravity();
  apply_input(input);
  multibody->addJointTorque(kCartLink, extra[0]);
  multibody->addJointTorque(kPoleLink, model.pole_angle.theta_sign * extra[1]);
  Eigen::Vector2d acceleration = articulated_body_accelerations();
  acceleration[1] *= model.pole_angle.theta_sign;
  return acceleration;
}

void BulletPlant::Impl::step_with_joint_dynamics(const PlantInput& input) {
  const int sign = model.pole_angle.theta_sign;
  if (config.integrator == BulletIntegrator::rk4) {
    // The step's result from FrictionalStepper over Bullet's own articulated-body accelerations,
    // then Bullet's step, which takes it in place of its RK4 increments (JointDynamicsWorld). The
    // evaluations leave the multibody at their stage state; it is written back once, after them.
    const JointState start = read_state();
    JointState end = start;
    joint_forces = stepper.step(end, config.dt, [&](const JointState& q, const Eigen::Vector2d& extra) -> Eigen::Vector2d {
      return accelerations_at(q, input, extra);
    });
    multibody->clearForcesAndTorques();
    write_state(start);
    bullet::StepReplacement replacement;
    replacement.velocity = {end.x_dot, sign * end.theta_dot};
    replacement.position_change = {end.x - start.x, sign * (end.theta - start.theta)};
    if (!direct) apply_input(input);  // the world's RK4 runs on them before the replacement
    world_step(replacement);
    return;
  }
  // Semi-implicit Euler: damping from the velocity at the start of the step (explicit), friction
  // by the velocity motors inside Bullet's constraint solve.
  const JointState start = read_state();
  const Eigen::Vector2d damping = -dynamics.damping.cwiseProduct(Eigen::Vector2d(start.x_dot, start.theta_dot));
  multibody->addJointTorque(kCartLink, damping[0]);
  multibody->addJointTorque(kPoleLink, sign * damping[1]);
  apply_input(input);
  world_step(std::nullopt);
  joint_forces = JointDynamicsForces{};
  joint_forces.damping = damping;
  for (int link = 0; link < kNumLinks; ++link) {
    const auto& motor = friction_motors[static_cast<size_t>(link)];
    if (!motor) continue;
    const double impulse = motor->getAppliedImpulse(0);
    joint_forces.friction[link] = (link == kPoleLink ? sign : 1) * impulse / config.dt;
    // Below its bound, the motor held the joint: stuck.
    joint_forces.stuck[static_cast<size_t>(link)] =
        std::abs(impulse) < dynamics.friction[link] * config.dt * (1.0 - 1e-9);
  }
}

void BulletPlant::Impl::world_step(const std::optional<bullet::StepReplacement>& replacement) {
  if (direct) {
    bullet::DirectStepSettings settings;
    settings.dt = config.dt;
    settings.gravity = world->getGravity();
    settings.joint_feedback_in_world_space = world->getSolverInfo().m_jointFeedbackInWorldSpace;
    settings.joint_feedback_in_joint_frame = world->getSolverInfo().m_jointFeedbackInJointFrame;
    if (config.integrator == BulletIntegrator::semi_implicit) {
      bullet::direct_semi_implicit_step(*multibody, settings, direct_scratch);
    } else if (replacement) {
      bullet::direct_replaced_rk4_step(*multibody, settings, *replacement);
    } else {
      bullet::direct_rk4_step(*multibody, settings, direct_scratch);
    }
    last_substeps = 1;  // what stepSimulation(dt, 0) returns
    return;
  }
  world->replaced_body = multibody.get();
  world->replacement = replacement;
  last_substeps = world->stepSimulation(config.dt, setting::kMaxSubSteps);
  world->replacement.reset();
}

void BulletPlant::Impl::update_collider_transforms() {
  scratch_world_to_local.resize(kNumLinks + 1);
  scratch_local_origin.resize(kNumLinks + 1);
  multibody->updateCollisionObjectWorldTransforms(scratch_world_to_local, scratch_local_origin);
}

BulletPlant::BulletPlant(const ModelDescription& model, const BulletPlantConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}

BulletPlant::~BulletPlant() = default;

std::string BulletPlant::name() const { return "bullet"; }
double BulletPlant::dt() const { return impl_->config.dt; }
double BulletPlant::time() const { return impl_->time; }
double BulletPlant::velocity_limit() const { return setting::kMaxCoordinateVelocity; }

void BulletPlant::set_state(const JointState& state) {
  impl_->multibody->clearForcesAndTorques();
  impl_->multibody->clearConstraintForces();
  impl_->write_state(state);
  impl_->update_collider_transforms();
  impl_->time = 0.0;
  impl_->joint_forces = JointDynamicsForces{};
  impl_->joint_forces.damping =
      -impl_->dynamics.damping.cwiseProduct(Eigen::Vector2d(state.x_dot, state.theta_dot));
}

JointState BulletPlant::state() const { return impl_->read_state(); }

PlantSnapshot BulletPlant::snapshot() const {
  const btMultiBody& body = *impl_->multibody;
  PlantSnapshot s;
  s.engine = name();
  s.state = impl_->read_state();
  s.coordinates = {body.getJointPos(kCartLink), body.getJointPos(kPoleLink), body.getJointVel(kCartLink),
                   body.getJointVel(kPoleLink)};
  s.time = impl_->time;
  s.joint_forces = impl_->joint_forces;
  return s;
}

void BulletPlant::restore(const PlantSnapshot& s) {
  check_snapshot_engine(s, name(), 4);
  impl_->multibody->clearForcesAndTorques();
  impl_->multibody->clearConstraintForces();
  impl_->multibody->setJointPos(kCartLink, s.coordinates[0]);
  impl_->multibody->setJointPos(kPoleLink, s.coordinates[1]);
  impl_->multibody->setJointVel(kCartLink, s.coordinates[2]);
  impl_->multibody->setJointVel(kPoleLink, s.coordinates[3]);
  impl_->update_collider_transforms();
  impl_->time = s.time;
  impl_->joint_forces = s.joint_forces;
}

void BulletPlant::step(const PlantInput& input) {
  if (impl_->dynamics.any()) {
    impl_->step_with_joint_dynamics(input);
  } else {
    impl_->apply_input(input);  // gravity is added by the world inside stepSimulation
    impl_->world_step(std::nullopt);
  }
  impl_->time += impl_->config.dt;
}

JointDynamicsForces BulletPlant::joint_dynamics_forces() const { return impl_->joint_forces; }

Eigen::Vector2d BulletPlant::accelerations(const JointState& state, const PlantInput& input) {
  return impl_->accelerations(state, input, Eigen::Vector2d::Zero());
}

Eigen::Matrix2d BulletPlant::mass_matrix(const JointState& state) {
  // At zero velocity, without gravity or other forces, a unit generalized force on joint j gives
  // the accelerations M⁻¹ e_j exactly: two articulated-body passes give M⁻¹, then invert.
  const JointState saved = impl_->read_state();
  JointState at_rest = state;
  at_rest.x_dot = 0.0;
  at_rest.theta_dot = 0.0;
  impl_->write_state(at_rest);
  Eigen::Matrix2d inverse_mass;
  for (int joint = 0; joint < kNumLinks; ++joint) {
    impl_->multibody->clearForcesAndTorques();
    impl_->multibody->addJointTorque(joint, 1.0);
    inverse_mass.col(joint) = impl_->articulated_body_accelerations();
  }
  impl_->multibody->clearForcesAndTorques();
  impl_->write_state(saved);
  // In (x, θ): M_θ = S M_q S with S = diag(1, sign).
  const Eigen::Matrix2d mass = inverse_mass.inverse();
  const Eigen::Matrix2d sign = Eigen::Vector2d(1.0, impl_->model.pole_angle.theta_sign).asDiagonal();
  return sign * (0.5 * (mass + mass.transpose())) * sign;
}

Eigen::Isometry3d BulletPlant::link_pose(int link) const {
  const int multibody_link = impl_->multibody_link(link, "BulletPlant::link_pose");
  if (multibody_link >= 0) return impl_->X_W_model_link(link, multibody_link);
  return link_pose_in_world(impl_->model, link, impl_->read_state());
}

double BulletPlant::total_energy() const {
  const btMultiBody& mb = *impl_->multibody;
  std::array<btVector3, kNumLinks + 1> omega, velocity;  // base first, in each body (COM) frame
  mb.compTreeLinkVelocities(omega.data(), velocity.data());
  const Eigen::Vector3d gravity = to_eigen(impl_->world->getGravity());
  double energy = 0.0;
  for (int link = 0; link < kNumLinks; ++link) {
    const size_t body = static_cast<size_t>(link) + 1;
    const Eigen::Vector3d w = to_eigen(omega[body]);
    const Eigen::Vector3d inertia = to_eigen(mb.getLinkInertia(link));
    const double mass = mb.getLinkMass(link);
    const Eigen::Vector3d com = to_eigen(mb.localPosToWorld(link, btVector3(0, 0, 0)));
    energy += 0.5 * mass * to_eigen(velocity[body]).squaredNorm() + 0.5 * w.dot(inertia.cwiseProduct(w)) -
              mass * gravity.dot(com - impl_->com0_W[static_cast<size_t>(link)]);
  }
  return energy;
}


bool BulletPlant::has_track_limits() const { return impl_->track_limit != nullptr; }
bool BulletPlant::has_pole_limits() const { return impl_->pole_limit != nullptr; }
bool BulletPlant::steps_directly() const { return impl_->direct; }

}  // namespace cartpole
