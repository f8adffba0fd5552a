// Every engine value that changes Bullet's physics: applied to the live objects, and listed with
// Bullet's default, the value used, the value read back and why (check-model, run.json).
#include <sstream>

#include "src/plant/bullet_plant.h"
#include "src/plant/bullet_conversions.h"
#include "src/plant/bullet_plant_impl.h"

namespace cartpole {

using bullet::to_bullet;
using namespace bullet_plant_detail;

namespace bullet_plant_detail {

std::string format(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}
std::string format(bool value) { return value ? "true" : "false"; }
std::string format(const btVector3& v) {
  return format(v.x()) + " " + format(v.y()) + " " + format(v.z());
}
}  // namespace bullet_plant_detail

namespace {

std::string format_activation_state(int state) {
  switch (state) {
    case ACTIVE_TAG: return "ACTIVE_TAG";
    case ISLAND_SLEEPING: return "ISLAND_SLEEPING";
    case WANTS_DEACTIVATION: return "WANTS_DEACTIVATION";
    case DISABLE_DEACTIVATION: return "DISABLE_DEACTIVATION";
    case DISABLE_SIMULATION: return "DISABLE_SIMULATION";
    default: return std::to_string(state);
  }
}


}  // namespace

void BulletPlant::Impl::apply_engine_settings() {
  multibody->setLinearDamping(setting::kLinearDamping);
  multibody->setAngularDamping(setting::kAngularDamping);
  multibody->setMaxCoordinateVelocity(setting::kMaxCoordinateVelocity);
  multibody->setCanSleep(setting::kCanSleep);
  multibody->setHasSelfCollision(setting::kHasSelfCollision);
  multibody->setUseGyroTerm(setting::kUseGyroTerm);
  multibody->useRK4Integration(config.integrator == BulletIntegrator::rk4);
  for (auto& collider : colliders) collider->forceActivationState(setting::kColliderActivationState);
  if (track_limit) track_limit->setMaxAppliedImpulse(setting::kLimitMaxImpulse);
  if (pole_limit) pole_limit->setMaxAppliedImpulse(setting::kLimitMaxImpulse);
  world->setGravity(to_bullet(config.gravity_W));
  // stepSimulation(dt, 0) sets this every step; set it now too, so it reads back before a step.
  world->getSolverInfo().m_timeStep = config.dt;
}

std::vector<BulletPlant::Impl::SettingRow> BulletPlant::Impl::engine_rows() const {
  std::string activation, filter_mask;
  for (const auto& collider : colliders) {
    const std::string state = format_activation_state(collider->getActivationState());
    const std::string mask = std::to_string(collider->getBroadphaseHandle()->m_collisionFilterMask);
    if (activation.empty() || activation == state) activation = state; else activation += " " + state;
    if (filter_mask.empty() || filter_mask == mask) filter_mask = mask; else filter_mask += " " + mask;
  }
  const std::string no_limit = "none (unbounded)";
  auto bounds = [&](const std::optional<JointRange>& range) {
    return range ? format(range->lower) + " " + format(range->upper) : no_limit;
  };
  auto bounds_in_effect = [&](const std::unique_ptr<btMultiBodyJointLimitConstraint>& limit) {
    return limit ? format(limit->getLowerBound()) + " " + format(limit->getUpperBound()) : no_limit;
  };
  auto impulse = [&](const std::optional<JointRange>& range) {
    return range ? format(setting::kLimitMaxImpulse) : no_limit;
  };
  auto impulse_in_effect = [&](const std::unique_ptr<btMultiBodyJointLimitConstraint>& limit) {
    return limit ? format(limit->getMaxAppliedImpulse()) : no_limit;
  };
  const btMultiBody& mb = *multibody;
  return {
      {{"multibody.linear_damping", "0.04", format(setting::kLinearDamping),
        "Bullet adds -m*k*(1+|v|)*v to every link (91 % of a 5 s free swing's energy); the model has none"},
       format(mb.getLinearDamping())},
      {{"multibody.angular_damping", "0.04", format(setting::kAngularDamping),
        "the same damping on angular velocity"},
       format(mb.getAngularDamping())},
      {{"multibody.max_coordinate_velocity", "100", format(setting::kMaxCoordinateVelocity),
        "every joint velocity is clamped to it (m/s, rad/s); the scenarios reach 52 m/s"},
       format(mb.getMaxCoordinateVelocity())},
      {{"multibody.can_sleep", "constructor argument (Bullet's examples pass true)",
        format(setting::kCanSleep), "a resting pole must not freeze while a force may still act"},
       format(mb.getCanSleep())},
      {{"multibody.has_self_collision", "true", format(setting::kHasSelfCollision),
        "rail, cart and pole overlap by design and must never collide"},
       format(mb.hasSelfCollision())},
      {{"multibody.use_gyro_term", "true", format(setting::kUseGyroTerm),
        "omega x I omega is part of the rigid-body equations: kept, stated explicitly"},
       format(mb.getUseGyroTerm())},
      {{"multibody.use_rk4_integration", "false", format(config.integrator == BulletIntegrator::rk4),
        "BulletPlantConfig.integrator = " + to_string(config.integrator)},
       format(mb.isUsingRK4Integration())},
      {{"collider.activation_state", "ACTIVE_TAG (deactivates after 2 s at rest)",
        format_activation_state(setting::kColliderActivationState),
        "a sleeping collider makes Bullet skip the whole multibody"},
       activation},
      {{"collider.collision_filter_mask", "-1 (AllFilter)", std::to_string(setting::kColliderFilterMask),
        "colliders exist only so the track-limit constraint is solved; mask 0: no contacts ever"},
       filter_mask},
      {{"world.contact_manifolds", "one per overlapping collider pair",
        "0", "the filter mask and has_self_collision = false leave no pair to collide"},
       std::to_string(dispatcher->getNumManifolds())},
      {{"world.gravity", "0 -10 0", format(to_bullet(config.gravity_W)), "BulletPlantConfig.gravity_W"},
       format(world->getGravity())},
      {{"world.step_size", "1/60 s (stepSimulation(dt) steps in fixed 1/60 s substeps)", format(config.dt),
        "BulletPlantConfig.dt, via stepSimulation(dt, 0)"},
       format(world->getSolverInfo().m_timeStep)},
      {{"world.substeps_per_step", "0 or more (a call doing 0 substeps drops the applied forces)",
        std::to_string(1), "stepSimulation(dt, 0) integrates exactly one step of dt per call"},
       last_substeps < 0 ? "not stepped yet" : std::to_string(last_substeps)},
      {{"track_limit.bounds", "none", bounds(layout.track_limits),
        "the cart joint's URDF limits when inside +-1e5 m (btMultiBodyJointLimitConstraint)"},
       bounds_in_effect(track_limit)},
      {{"track_limit.max_applied_impulse", "100", impulse(layout.track_limits),
        "the end stop must hold the cart whatever its speed (N*s per step)"},
       impulse_in_effect(track_limit)},
      {{"pole_limit.bounds", "none", bounds(layout.pole_limits),
        "a revolute pole joint's URDF limits (continuous: none)"},
       bounds_in_effect(pole_limit)},
      {{"pole_limit.max_applied_impulse", "100", impulse(layout.pole_limits),
        "the stop must hold the pole whatever its speed (N*m*s per step)"},
       impulse_in_effect(pole_limit)},
  };
}

std::vector<EngineSetting> BulletPlant::engine_settings() const {
  std::vector<EngineSetting> settings;
  for (const auto& row : impl_->engine_rows()) settings.push_back(row.setting);
  return settings;
}

std::vector<EngineSetting> BulletPlant::engine_settings_in_effect() const {
  std::vector<EngineSetting> settings;
  for (const auto& row : impl_->engine_rows()) {
    settings.push_back(row.setting);
    settings.back().value_used = row.in_effect;
  }
  return settings;
}

}  // namespace cartpole
