// One experiment on the project's own plant: the closed-form plant (AnalyticPlant's mass matrix
// and generalized forces) stepped by the project's RK4 + joint-dynamics stepper
// (FrictionalStepper), for a set of parameter values. Coulomb friction is either exact (the
// stepper's stick-slip events, as the analytic engine runs it: the check after the fit) or
// smoothed, −f·tanh(q̇/v), which a least-squares solver needs (the exact force jumps with the sign
// of the velocity). The fit itself runs ReducedCartPole (reduced_cart_pole.h), a templated copy
// of the smoothed model that Ceres differentiates; this is its reference in the tests.
#pragma once

#include <memory>
#include <vector>

#include "cartpole/core/signals.h"
#include "src/plant/analytic_plant.h"
#include "cartpole/plant/joint_dynamics.h"
#include "src/identify/experiment_log.h"
#include "src/identify/identification_parameters.h"

namespace cartpole::identify {

// The velocities at which the smoothed friction reaches tanh(1) = 76 % of its full value.
inline constexpr double kCartFrictionSmoothing = 0.002;  // m/s
inline constexpr double kPoleFrictionSmoothing = 0.002;  // rad/s

enum class FrictionModel { smoothed, exact };

class PlantPrediction {
 public:
  // Throws cartpole::Error when the mass properties are not a valid cart-pole
  // (model_with_mass_properties()); damping and friction go to the stepper as they are.
  PlantPrediction(const ModelDescription& base, const ParameterValues& values, double physics_step, double gravity,
                  FrictionModel friction);

  // The predicted (x, θ) at samples first .. first+count-1 of `log`, starting from `state` at
  // sample `first`, the commanded force delayed by `delay_steps` physics steps and scaled by the
  // actuator gain. Needs first·substeps >= delay_steps.
  void predict(const ExperimentLog& log, size_t first, size_t count, JointState state, int delay_steps,
               std::vector<double>& x, std::vector<double>& theta);

  // The force the plant gets over physics step `step` (counted from the log's first sample).
  double applied_force(const ExperimentLog& log, long long step, int delay_steps) const;

  double gain() const { return gain_; }

 private:
  Eigen::Vector2d accelerations(const JointState& q, double cart_force, const Eigen::Vector2d& extra);

  AnalyticPlant plant_;
  FrictionalStepper stepper_;
  Eigen::Vector2d smoothed_friction_ = Eigen::Vector2d::Zero();  // N, N·m (smoothed model only)
  double physics_step_;
  double gain_;
};

}  // namespace cartpole::identify
