// The check of a fitted model on the engine plant: each experiment's recorded force replayed
// open-loop on Bullet (integrator rk4; the model with the identified model_overrides applied), from the fitted
// initial state of every segment over a horizon, against the measurements. It tests what the
// closed-form fit cannot: that the identified.yaml overrides, given to the engine every scenario
// runs on, predict the rig.
#pragma once

#include <vector>

#include "cartpole/model/model_description.h"
#include "src/identify/experiment_log.h"
#include "src/identify/shooting_problem.h"

namespace cartpole::identify {

struct ReplayError {
  double rms_x = 0.0;      // m
  double rms_theta = 0.0;  // rad
  size_t windows = 0;
  double horizon = 0.0;    // s
};

// `segments` are every segment of the fit; those of log `log_index` give the windows' starts. The
// measurement is compared with the prediction plus the sensor angle offset; `gain` scales the
// force, which arrives `delay_steps` physics steps late.
ReplayError replay_on_bullet(const ModelDescription& model, const ExperimentLog& log, size_t log_index,
                             const std::vector<Segment>& segments, double gravity, double gain, double theta_offset,
                             int delay_steps, double horizon);

}  // namespace cartpole::identify
