// The pass/fail boundary of one number by bisection: a coarse pre-scan over [lower, upper] (ends
// included) finds the direction (which end passes) and refuses a bracket that does not bracket
// (both ends pass, or both fail) or that is not monotone (pass, fail, pass along the scan: more
// than one change), saying what each scanned value gave; then the bracket with the change is
// cut into `parallel` + 1 parts per round (plain bisection for 1), until it is no wider than the
// tolerance. Values can be snapped to multiples of a quantum (a delay in whole physics steps):
// the search then also stops when no value is left strictly inside the bracket.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace cartpole {

struct ProbeOutcome {
  bool passed = false;
  std::string result;  // what the run gave, for messages: "completed", "fell at 2.31 s"
  long long run = -1;  // the caller's index of the run
};

struct Probe {
  double value = 0.0;
  ProbeOutcome outcome;
};

// Evaluates the values (as many as given, e.g. in parallel) and returns one outcome per value.
using ProbeBatch = std::function<std::vector<ProbeOutcome>(const std::vector<double>& values)>;

struct BoundarySearchSettings {
  double lower = 0.0, upper = 1.0;
  double tolerance = 0.01;  // absolute, > 0
  double quantum = 0.0;     // > 0: every value probed is a whole multiple of it
  int prescan_points = 5;   // >= 2, the ends included
  int parallel = 1;         // values per bisection round
};

enum class BoundaryOutcome { found, both_pass, both_fail, not_monotone };
std::string to_string(BoundaryOutcome outcome);

struct BoundaryResult {
  BoundaryOutcome outcome = BoundaryOutcome::found;
  bool low_passes = true;      // the direction: lower end passes, upper fails (found only)
  double pass_value = 0.0;     // the final bracket: the passing value nearest the boundary
  double fail_value = 0.0;     // and the failing one
  double boundary() const { return 0.5 * (pass_value + fail_value); }
  std::vector<Probe> probes;   // every value probed, in order
  std::string message;         // for a refusal: what the scan gave ("0: completed; 0.5: fell at 1.2 s")
};

// Throws cartpole::Error for settings out of range (lower >= upper, tolerance <= 0, ...).
BoundaryResult search_boundary(const BoundarySearchSettings& settings, const ProbeBatch& evaluate);

}  // namespace cartpole
