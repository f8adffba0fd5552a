#include "src/margins/predicted_margins.h"

#include <cmath>
#include <memory>

#include "controllers/baselines/lqr_controller.h"
#include "src/core/number_format.h"
#include "src/scenario/controller_nominal.h"

namespace cartpole {
namespace {

constexpr const char* kChannelNames[4] = {"x", "x_dot", "theta", "theta_dot"};

std::string number(double value) { return format_audit_number(value); }

}  // namespace

PredictedMargins predict_margins(const Scenario& scenario) {
  PredictedMargins p;
  const std::unique_ptr<Controller> controller = scenario.controller->make();
  const std::optional<std::array<double, 4>> gain = controller->linear_state_feedback();
  if (!gain) {
    p.unavailable = "controller '" + scenario.controller_type + "' is not linear state feedback (F = -K s)";
    return p;
  }
  const double period = scenario.dt * scenario.control_steps;
  const SensorChannelConfig* channels[4] = {&scenario.sensors.x, &scenario.sensors.x_dot, &scenario.sensors.theta,
                                            &scenario.sensors.theta_dot};
  std::vector<int> delay_steps(4, 0);
  for (int i = 0; i < 4; ++i) {
    const SensorChannelConfig& c = *channels[i];
    const std::string name = std::string("sensors.") + kChannelNames[i];
    if (c.rate_hz > 0.0) {
      p.unavailable = name + ".rate_hz " + number(c.rate_hz) + " Hz: a channel with its own sample rate is not in "
                      "the linear analysis";
      return p;
    }
    if (c.source == VelocitySource::finite_difference) {
      p.unavailable = name + ".source finite_difference: velocities by differences are not in the linear analysis";
      return p;
    }
    // The simulator rounds a delay to whole physics steps (Sensors); the analysis needs whole periods.
    const double physics_steps = std::round(c.delay / scenario.dt);
    const double periods = physics_steps / scenario.control_steps;
    if (periods != std::floor(periods)) {
      p.unavailable = name + ".delay " + number(c.delay) + " s is not a whole number of control periods (" +
                      number(period) + " s)";
      return p;
    }
    delay_steps[static_cast<size_t>(i)] = static_cast<int>(periods);
    if (c.noise_std > 0.0) p.assumptions.push_back(name + ".noise_std " + number(c.noise_std) + ": noise is not in it");
    if (c.bias != 0.0) p.assumptions.push_back(name + ".bias " + number(c.bias) + ": a bias is not in it");
    if (c.resolution > 0.0) {
      p.assumptions.push_back(name + ".resolution " + number(c.resolution) + ": quantization is not in it");
    }
  }
  if (std::isfinite(scenario.actuator.force_limit)) {
    p.assumptions.push_back("saturation: |F| <= " + number(scenario.actuator.force_limit) +
                            " N (actuator.force_limit or the cart joint's effort) is not in it");
  }
  if (std::isfinite(scenario.actuator.rate_limit)) {
    p.assumptions.push_back("rate limit: |dF/dt| <= " + number(scenario.actuator.rate_limit) + " N/s is not in it");
  }
  for (const Joint& joint : scenario.model.joints) {
    if (joint.friction > 0.0) {
      p.assumptions.push_back("friction: joint '" + joint.name + "' Coulomb friction " + number(joint.friction) +
                              " is not in it");
    }
    if (joint.damping > 0.0) {
      p.assumptions.push_back("damping: joint '" + joint.name + "' damping " + number(joint.damping) +
                              " is not in it");
    }
  }
  p.plant = nominal_from_model(scenario.model, scenario.gravity);
  const LinearCartPole linear = linearize_upright(p.plant);
  Eigen::RowVector4d K;
  for (int i = 0; i < 4; ++i) {
    p.gain[static_cast<size_t>(i)] = scenario.actuator.gain * (*gain)[static_cast<size_t>(i)];
    K[i] = p.gain[static_cast<size_t>(i)];
  }
  p.loop = make_sampled_loop(linear.A, linear.B, K, period, delay_steps);
  try {
    p.margins = compute_loop_margins(p.loop);
  } catch (const Error& e) {
    p.unavailable = e.what();
    return p;
  }
  if (const auto* lqr = dynamic_cast<const LqrController*>(controller.get())) {
    p.riccati_solution = lqr->riccati_solution();
  }
  return p;
}

}  // namespace cartpole
