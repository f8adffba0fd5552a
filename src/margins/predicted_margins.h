// The predicted margins of a scenario's controller on its plant (src/margins/loop_margins.h):
// the plant linearized about upright from the scenario's model as the nominal code does
// (nominal_from_model(), so joint damping and friction are not in it), the controller's linear
// state-feedback gain (Controller::linear_state_feedback) times actuator.gain, the control period
// as the zero-order hold, and the sensor delays as whole control periods. What the analysis leaves
// out that the scenario has (saturation, a rate limit, friction, noise, quantization) is listed
// in `assumptions`; what it cannot represent at all (a sensor with its own rate, velocities by
// finite differences, a delay that is not a whole number of control periods, a controller that
// is not linear state feedback) makes the prediction unavailable, saying why.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "src/margins/loop_margins.h"
#include "src/scenario/scenario.h"

namespace cartpole {

struct PredictedMargins {
  std::optional<std::string> unavailable;  // why there is no prediction; set: the rest is empty
  NominalCartPole plant;                   // the linearization's parameters
  std::array<double, 4> gain{};            // K of F = -K s, actuator.gain included
  SampledLoop loop;
  LoopMargins margins;
  std::vector<std::string> assumptions;    // "saturation: |F| <= 10 N is not in the linear analysis"
  // The LQR's Riccati solution (V = s^T P s) when the controller is an LQR: the Lyapunov estimate
  // of the region of attraction uses it.
  std::optional<Eigen::Matrix4d> riccati_solution;
};

PredictedMargins predict_margins(const Scenario& scenario);

}  // namespace cartpole
