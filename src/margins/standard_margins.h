// The standard margins of `cartpole margins`, each one number searched on the engine between two
// bracket ends (docs/margins.md):
//   delay          s    added to every sensor channel's delay (for static state feedback the loop's
//                       input delay: a delay anywhere in a single loop is the same loop delay)
//   gain_down      1    actuator.gain factor below 1 (times the scenario's own gain)
//   gain_up        1    actuator.gain factor above 1
//   theta_noise    rad  added to sensors.theta.noise_std
//   pole_mass      1    factor on the pole link's mass (model_overrides)
//   pole_com       1    factor on the pole link's COM position (model_overrides), shorter pole
//   cart_friction  N    the cart joint's Coulomb friction (model_overrides)
//   disturbance:L  1    factor on the amplitude of the disturbance labelled L
// A model-based controller keeps its own nominal plant (controller.nominal pinned to the
// scenario's), so a changed model is a mismatch, not a redesign.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/margins/predicted_margins.h"
#include "src/scenario/scenario.h"

namespace cartpole {

struct MarginKnob {
  std::string name;
  std::string unit;
  std::string meaning;        // one line for the table and the report
  double lower = 0.0, upper = 1.0;  // the default bracket
  double quantum = 0.0;       // values are whole multiples of it (a delay: physics steps)
  double nominal = 0.0;       // the scenario's own value (the margin is measured from it)
  bool linear_prediction = false;  // the linear analysis predicts this boundary
  std::function<std::vector<std::string>(double)> overrides;  // the --set lines for a value
};

// Every standard margin of `scenario` (loaded with the base overrides) in the order above. The
// default brackets: delay 0 to 0.2 s (or 3 × the predicted delay margin), gain_down 0 to 1,
// gain_up 1 to 20 (or 2 × the predicted upper gain margin, at most 1e4), theta_noise 0 to 1 rad,
// pole_mass 1 to 10, pole_com 0.1 to 1, cart_friction the model's to 100 N, disturbances 0 to 10;
// a delay is shorter than half the run.
std::vector<MarginKnob> standard_margins(const Scenario& scenario, const PredictedMargins* predicted = nullptr);

// The names standard_margins() gives, for --only's message.
std::vector<std::string> margin_names(const std::vector<MarginKnob>& knobs);

}  // namespace cartpole
