// `cartpole margins SCENARIO`: every standard margin (src/margins/standard_margins.h)
// searched on the engine (src/margins/boundary_search.h), beside the linear prediction
// (src/margins/predicted_margins.h) where there is one. Where the two differ by more than
// the search's tolerance, the boundary runs' own data say which assumption of the linear analysis
// the engine violated: saturation (the actuator limited the force in the passing boundary run),
// friction (Coulomb friction acted), sampling (the failing run oscillates within a decade of the
// control rate) or nonlinearity (|θ| beyond 0.25 rad, where sin θ / θ < 0.99).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/margins/boundary_search.h"
#include "src/margins/margin_runs.h"
#include "src/margins/predicted_margins.h"
#include "src/margins/standard_margins.h"

namespace cartpole {

struct MarginStudySettings {
  double tolerance = 0.01;  // fraction of each bracket's width
  int workers = 1;          // runs at once
  int prescan_points = 5;
  std::vector<std::string> only;  // names; empty: all
  std::map<std::string, std::pair<double, double>> brackets;  // name -> (lower, upper) replacing the default
  std::string out;          // DIR, for the reproduce commands (DIR/runs/<name>_pass)
};

struct MarginRow {
  MarginKnob knob;
  double lower = 0.0, upper = 1.0;
  double tolerance = 0.0;  // absolute: fraction × width, at least the quantum
  BoundaryResult search;
  std::vector<RunFacts> runs;  // one per probe, in the same order
  std::optional<double> predicted;
  std::string predicted_note;  // why there is none, or how it was found
  std::optional<bool> agrees;  // |measured - predicted| <= tolerance
  std::vector<std::string> violations;  // the linear analysis's assumptions the boundary runs broke
  std::string pass_command, fail_command;  // reproduce the two boundary runs
  const RunFacts* facts_of(double value) const;
};

struct MarginStudy {
  std::string scenario_file;
  std::string scenario_name;
  PassCriterion criterion = PassCriterion::status;
  double tolerance_fraction = 0.01;
  int workers = 1;
  PredictedMargins predicted;
  std::vector<MarginRow> rows;
  long long runs = 0;
};

// The phase margin the measured delay margin implies: the lag ω τ it adds at the gain crossover
// that sets the predicted delay margin (degrees). nullopt without both.
std::optional<double> phase_margin_from_measured_delay(const MarginStudy& study);

// Throws cartpole::Error for an --only or --bracket name the scenario has no margin of (naming the
// ones it has), or a bracket with lower >= upper.
MarginStudy run_margin_study(const MarginRuns& runs, const MarginStudySettings& settings);

// The stability boundary of `knob` in the linear analysis: bisection on whether the scenario with
// the knob's overrides still has a stable linear loop (predict_margins). nullopt when the ends do
// not bracket one.
std::optional<double> linear_stability_boundary(const MarginRuns& runs, const MarginKnob& knob, double lower,
                                                double upper);

}  // namespace cartpole
