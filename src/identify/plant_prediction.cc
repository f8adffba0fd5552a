#include "src/identify/plant_prediction.h"

#include <cmath>

namespace cartpole::identify {
namespace {

JointDynamics stepper_dynamics(const ParameterValues& v, FrictionModel friction) {
  JointDynamics d;
  d.damping = {at(v, ParameterKey::cart_damping), at(v, ParameterKey::pole_damping)};
  // Smoothed, the friction is part of the acceleration function instead: the stepper then has
  // no sign to switch and no events to locate.
  if (friction == FrictionModel::exact) d.friction = {at(v, ParameterKey::cart_friction), at(v, ParameterKey::pole_friction)};
  return d;
}

AnalyticPlantConfig plant_config(double physics_step, double gravity) {
  AnalyticPlantConfig c;
  c.dt = physics_step;
  c.gravity_W = Eigen::Vector3d(0.0, 0.0, -gravity);
  return c;
}

}  // namespace

PlantPrediction::PlantPrediction(const ModelDescription& base, const ParameterValues& values, double physics_step,
                                 double gravity, FrictionModel friction)
    : plant_(model_with_mass_properties(base, values), plant_config(physics_step, gravity)),
      stepper_(stepper_dynamics(values, friction)),
      physics_step_(physics_step),
      gain_(at(values, ParameterKey::actuator_gain)) {
  if (friction == FrictionModel::smoothed) {
    smoothed_friction_ = {at(values, ParameterKey::cart_friction), at(values, ParameterKey::pole_friction)};
  }
}

Eigen::Vector2d PlantPrediction::accelerations(const JointState& q, double cart_force, const Eigen::Vector2d& extra) {
  PlantInput input;
  input.cart_force = cart_force + extra[0] - smoothed_friction_[0] * std::tanh(q.x_dot / kCartFrictionSmoothing);
  input.pole_joint_torque = extra[1] - smoothed_friction_[1] * std::tanh(q.theta_dot / kPoleFrictionSmoothing);
  return plant_.accelerations(q, input);
}

double PlantPrediction::applied_force(const ExperimentLog& log, long long step, int delay_steps) const {
  const long long delayed = step - delay_steps;
  const long long sample = delayed < 0 ? 0 : delayed / log.substeps;
  return gain_ * log.force[static_cast<size_t>(sample)];
}

void PlantPrediction::predict(const ExperimentLog& log, size_t first, size_t count, JointState state, int delay_steps,
                              std::vector<double>& x, std::vector<double>& theta) {
  x.resize(count);
  theta.resize(count);
  long long step = static_cast<long long>(first) * log.substeps;
  for (size_t k = 0; k < count; ++k) {
    x[k] = state.x;
    theta[k] = state.theta;
    if (k + 1 == count) break;
    for (int s = 0; s < log.substeps; ++s, ++step) {
      const double force = applied_force(log, step, delay_steps);
      stepper_.step(state, physics_step_, [&](const JointState& q, const Eigen::Vector2d& extra) {
        return accelerations(q, force, extra);
      });
    }
  }
}

}  // namespace cartpole::identify
