// Multiple shooting: every experiment is cut into segments of a few hundred milliseconds, each
// with its own initial state (x, θ, ẋ, θ̇) as unknowns beside the shared physical parameters, and
// the residuals are the measured minus the predicted x and θ at every sample of every segment,
// divided by the channel's noise level. Short segments keep an unstable upright from blowing up
// the prediction (and the cost) however far the start is from the truth; the segments' initial
// states are nuisance parameters, eliminated again for the statistics (fit_statistics.h).
#pragma once

#include <ceres/ceres.h>

#include <functional>
#include <memory>
#include <vector>

#include "src/identify/experiment_log.h"
#include "src/identify/identification_parameters.h"
#include "src/identify/plant_prediction.h"
#include "src/identify/reduced_cart_pole.h"

namespace cartpole::identify {

struct Segment {
  size_t log = 0;    // index into the logs
  size_t first = 0;  // first sample
  size_t count = 0;  // samples, first one included
  std::array<double, 4> state{};  // x, θ, ẋ, θ̇ at `first` (the unknowns)
};

// A robust loss on each segment's residuals (`identify --loss`): a segment whose weighted RMS
// residual is above loss_scale (in units of the noise) counts less, so one segment spoilt by an
// event the model lacks (a knock, a cable snag, a dropped sample) does not pull the fit. Applied
// per segment, the unit of a multiple-shooting residual block.
enum class SegmentLoss { none, huber, cauchy };

struct ShootingSetup {
  const ModelDescription* base = nullptr;
  const std::vector<ExperimentLog>* logs = nullptr;
  std::vector<double> gravity;         // per log, m/s²
  std::vector<ParameterKey> free;      // fitted, in this order
  ParameterValues start{};             // fixed values and the starting point of the free ones
  std::vector<double> scale;           // per free key: the fit's variable is value / scale
  int delay_steps = 0;
  double sigma_x = 1e-3;               // m, residual weight 1/sigma
  double sigma_theta = 1e-3;           // rad
  // The smoothed Coulomb friction's tanh(v / smoothing) (the fit's final refinement sharpens it).
  double cart_smoothing = kCartFrictionSmoothing;  // m/s
  double pole_smoothing = kPoleFrictionSmoothing;  // rad/s
  SegmentLoss loss = SegmentLoss::none;
  double loss_scale = 3.0;  // weighted RMS residual of a segment at which the loss bends
};

// Segments of about `segment_seconds` covering every log from the first sample the longest delay
// searched leaves a known force for, with initial states from the measurements
// (measured velocities when logged, central differences otherwise).
std::vector<Segment> make_segments(const std::vector<ExperimentLog>& logs, double segment_seconds, int max_delay_steps);

// The free values from the fit's variables.
ParameterValues values_of(const ShootingSetup& setup, const std::vector<double>& variables);

// One Ceres problem over the segments (whose states it updates) and `variables` (the scaled free
// parameters, updated). Each segment's residual block runs ReducedCartPole (the closed-form plant
// with smoothed friction) with automatic derivatives; physical parameters are bounded below.
class ShootingProblem {
 public:
  ShootingProblem(const ShootingSetup& setup, std::vector<Segment>& segments, std::vector<double>& variables);
  // `should_stop` (may be empty) is asked after every iteration; true ends the solve early.
  ceres::Solver::Summary solve(int max_iterations, const std::function<bool()>& should_stop = {});
  // The weighted residuals and their Jacobian (columns: variables, then each segment's state) at
  // the current values. Throws cartpole::Error if the cost cannot be evaluated there.
  void evaluate(std::vector<double>& residuals, ceres::CRSMatrix* jacobian);
  ceres::Problem& problem() { return problem_; }

 private:
  const ShootingSetup& setup_;
  std::vector<Segment>& segments_;
  std::vector<double>& variables_;
  std::vector<ReducedGeometry> geometry_;  // per log (its gravity); the cost functions refer to it
  ceres::Problem problem_;
};

// The unweighted residuals (measured − predicted) of every segment: x in m, θ in rad, for the
// noise estimate and the checks after the fit. Smoothed: the fit's own model (ReducedCartPole at
// the setup's smoothing); exact: the project's plant with stick-slip friction (PlantPrediction).
struct SegmentResiduals {
  std::vector<double> x, theta;
};
SegmentResiduals raw_residuals(const ShootingSetup& setup, const std::vector<Segment>& segments,
                               const ParameterValues& values, FrictionModel friction);

}  // namespace cartpole::identify
