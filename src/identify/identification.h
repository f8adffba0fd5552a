// `cartpole identify` without the command line: reads the model and the logs, chooses what is
// fitted and what is fixed, runs the multiple-shooting fit (with the input delay searched over
// whole physics steps), the statistics, the unsmoothed-friction check and the Bullet replay.
#pragma once

#include <ceres/ceres.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "src/identify/experiment_log.h"
#include "src/identify/fit_statistics.h"
#include "src/identify/identification_parameters.h"
#include "src/identify/bullet_replay.h"
#include "src/identify/shooting_problem.h"
#include "src/identify/holdout_check.h"

namespace cartpole::identify {

struct IdentifyOptions {
  std::string model_path;
  std::vector<std::string> logs;
  std::vector<std::string> fit;  // keys; empty: the defaults (default_fit_keys())
  std::vector<std::string> fix;  // "KEY=VALUE"
  double segment_seconds = 0.25;
  SegmentLoss loss = SegmentLoss::none;  // --loss: a robust loss per segment (shooting_problem.h)
  double loss_scale = 3.0;               // --loss-scale
  int max_delay_steps = 10;      // the delay search's range, when input.delay is fitted
  double gravity = 9.8;          // m/s², for CSV logs (a run directory has its own)
  double replay_horizon = 1.0;   // s
  std::vector<std::string> holdouts;  // logs predicted but not fitted (holdout_check.h)
  double holdout_horizon = 2.0;       // s
  // Asked after every solver iteration; true stops the fit with cartpole::Interrupted (SIGINT).
  std::function<bool()> should_stop;
};

// cart.mass, pole.com, pole.inertia (pole.mass held: the data determine M + m, m·l and J + m·l²,
// one combination fewer than the four mass properties), both dampings and both frictions.
std::vector<std::string> default_fit_keys();

struct ParameterResult {
  ParameterKey key;
  double model_value = 0.0;  // the URDF's
  double value = 0.0;        // fitted, fixed or the model's
  enum class Role { fitted, fixed, model } role = Role::model;
  bool identifiable = true;     // fitted only
  double standard_error = 0.0;  // fitted and identifiable only
  double unseen_variance_ratio = 0.0;
};

struct CombinationResult {
  std::string name;  // "M + m"
  std::string unit;
  double value = 0.0;
  double standard_error = 0.0;
  bool determined = false;
  bool involves_fitted = false;
};

struct DelayTrial {
  int steps = 0;
  double sigma_x = 0.0, sigma_theta = 0.0;  // the residuals' RMS at this delay
  double log_likelihood = 0.0;              // Gaussian, per-channel variances at their ML value
  int iterations = 0;                       // Ceres iterations of this trial's fit
};

struct ExperimentResult {
  std::string source;
  size_t samples = 0;
  double sample_interval = 0.0;
  int substeps = 1;
  double gravity = 0.0;
  ReplayError replay_fitted;  // Bullet, identified model
  ReplayError replay_given;   // Bullet, the --model as given
  // The fit's prediction at the optimum (as measured: with the angle offset) beside the
  // measurement, at every sample a segment covers (report.html plots them).
  std::vector<double> t, measured_x, measured_theta, predicted_x, predicted_theta;
};

struct IdentificationResult {
  std::string model_path;
  ModelDescription model;  // as loaded
  std::vector<ParameterResult> parameters;  // every key, table order
  std::vector<ParameterKey> fitted;         // the free ones, in the covariance's order
  Eigen::MatrixXd covariance;               // of the fitted values (identifiable ones meaningful)
  Eigen::VectorXd singular_values;          // of the scaled reduced Jacobian, largest first
  double residual_variance = 0.0;           // of the weighted residuals
  std::vector<CombinationResult> combinations;
  int delay_steps = 0;
  bool delay_searched = false;
  bool delay_fixed = false;
  double physics_step = 0.0;                // s, of the first log (the delay's unit)
  std::vector<DelayTrial> delay_trials;
  double sigma_x = 0.0, sigma_theta = 0.0;  // RMS residuals, smoothed friction (the fit)
  double cart_smoothing = 0.0, pole_smoothing = 0.0;  // the final fit's friction smoothing, m/s and rad/s
  double exact_sigma_x = 0.0, exact_sigma_theta = 0.0;  // the same with exact Coulomb friction
  size_t segments = 0;
  double segment_seconds = 0.0;          // the fit's (--segment)
  double refined_segment_seconds = 0.0;  // the refinement's joined segments (0: not joined)
  std::string loss = "none";             // "huber at 3 sigma" with --loss
  size_t residuals = 0;
  int iterations = 0;         // Ceres iterations, every fit (delay trials and the final one)
  double solver_seconds = 0.0;  // wall time of those fits
  double solver_cpu_seconds = 0.0;  // the process's CPU time over them
  std::string termination;
  std::vector<ExperimentResult> experiments;
  std::vector<HoldoutResult> holdouts;
  std::vector<std::string> notes;  // identifiability, friction check

  const ParameterResult& parameter(ParameterKey key) const { return parameters[static_cast<size_t>(key)]; }
};

// Throws cartpole::Error for a bad model, log or option (naming it), cartpole::Interrupted when
// should_stop says so.
IdentificationResult identify(const IdentifyOptions& options);

}  // namespace cartpole::identify
