// The held-out experiment check of `cartpole identify --holdout LOG`: a log the fit never saw,
// predicted open-loop over windows of a horizon (2 s by default) by the fitted model, the model
// as given and, for a simulated rig's run directory, the rig's true model. Each window starts
// every `estimate_seconds`; its initial state is estimated from its own first `estimate_seconds`
// of measurements, with each model (4 unknowns, the parameters held), because a state read off a
// noisy, delayed log makes an unstable upright diverge within a second for any model. The
// recorded force is then replayed on Bullet over the whole window (bullet_replay.h) and the RMS
// error of x and θ over the window is the model's error. The true model gets the same windows and
// the same noisy log, so fitted / true is the error the fit adds (issue 21: within 2×).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "src/identify/bullet_replay.h"
#include "src/identify/experiment_log.h"
#include "src/identify/identification_parameters.h"

namespace cartpole::identify {

// A model as the check predicts with it: the URDF (mass properties and joint dynamics applied
// from `values`), the force gain, the sensor angle offset and the input delay.
struct HoldoutModel {
  ModelDescription base;
  ParameterValues values{};
  int delay_steps = 0;
};

struct HoldoutResult {
  std::string source;
  double horizon = 0.0;           // s, each window's length
  double estimate_seconds = 0.0;  // s, the part of each window its initial state is estimated from
  ReplayError fitted;
  ReplayError given;
  std::optional<ReplayError> truth;  // a simulated rig's run directory only
  std::string truth_description;     // what the truth is (or why there is none)
  std::optional<double> ratio_theta, ratio_x;  // fitted / truth
};

// The true model of a simulated rig: a run directory's own model (its scenario's model_overrides
// applied), actuator.gain, sensors.theta.bias and the θ sensor delay in physics steps. Empty with
// `why` set when the run's rig is not one the identifier's model can describe (disturbances, an
// actuator limit that acted, different x and θ delays) or the path is not a run directory.
std::optional<HoldoutModel> true_model_of_run(const std::string& path, std::string& why);

// Throws cartpole::Error naming the log when it is too short for one window of `horizon` after
// the first sample `max_delay_steps` leave a known force for (checked before the fit, too).
void check_holdout_length(const ExperimentLog& log, double horizon, int max_delay_steps);

// The prediction error of one model on `log` over the windows above. Throws cartpole::Error
// naming the log when it is too short for one window, or when the model is no cart-pole.
ReplayError holdout_prediction_error(const ExperimentLog& log, const HoldoutModel& model, double gravity, double horizon,
                                     double estimate_seconds, int max_delay_steps);

// The whole check of one held-out log (read with read_experiment_log; its gravity, or
// `default_gravity` for a CSV log).
HoldoutResult check_holdout(const ExperimentLog& log, const HoldoutModel& fitted, const HoldoutModel& given,
                            const std::optional<HoldoutModel>& truth, const std::string& truth_description,
                            double default_gravity, double horizon, double estimate_seconds);

// fit.json's "holdout" section and the lines `cartpole identify` prints.
nlohmann::ordered_json holdout_json(const std::vector<HoldoutResult>& results);
void print_holdout(const std::vector<HoldoutResult>& results, std::ostream& out);

}  // namespace cartpole::identify
