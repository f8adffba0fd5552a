// The runs of `cartpole margins`: the scenario file compiled once with the command's base --set
// overrides (compile_scenario), each run derived from it with its own (with_overrides: no file is
// read again) and run in one place (load(), run()), with what the comparison with the linear
// analysis needs from each run's tape kept as RunFacts (the tape itself is dropped).
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "cartpole/core/tape.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "src/scenario/scenario.h"

namespace cartpole {

// status: the run passes when it completes (the scenario's own fall angle and track decide).
// decaying: it also must be dying out: the largest |θ| over its last quarter below half that over
// its first quarter (a slowly growing oscillation that has not fallen yet fails, and so does a
// limit cycle the plant's nonlinearity holds: the small-amplitude, linear notion of stability),
// unless |θ| stays within 1e-9 rad over the last quarter (at rest: a start at the upright).
enum class PassCriterion { status, decaying };
std::string to_string(PassCriterion criterion);
PassCriterion pass_criterion_from_string(const std::string& text, const std::string& where);

struct RunFacts {
  std::vector<std::string> overrides;  // the run's own, after the base ones
  RunStatus status = RunStatus::completed;
  double t_end = 0.0;
  bool passed = false;
  std::string result;  // "completed", "fell at 2.3 s", "completed, not decaying (...)"
  double max_abs_theta = 0.0;       // rad
  double max_abs_force = 0.0;       // N applied
  double limiting_fraction = 0.0;   // of the steps the actuator limited the force
  double friction_fraction = 0.0;   // of the steps a joint's Coulomb friction acted (force != 0)
  double oscillation_hz = 0.0;      // from the sign changes of θ over the run
};

class MarginRuns {
 public:
  // Compiles the base: throws cartpole::Error for a bad scenario or base override.
  MarginRuns(std::string scenario_file, std::vector<std::string> base_overrides, PassCriterion criterion,
             const std::atomic<bool>* interrupt = nullptr);

  // The scenario with the base overrides and `overrides` (throws cartpole::Error as
  // compile_scenario does, naming the --set line).
  CompiledScenario compile(const std::vector<std::string>& overrides) const;
  Scenario load(const std::vector<std::string>& overrides = {}) const { return compile(overrides).scenario(); }
  // One run. Throws cartpole::Interrupted when the run was interrupted.
  RunFacts run(const std::vector<std::string>& overrides) const;
  // Independent runs on up to `threads` threads, results in the order given; the first error of
  // any run is rethrown after the others stopped.
  std::vector<RunFacts> run_all(const std::vector<std::vector<std::string>>& batch, int threads) const;
  long long runs_done() const { return runs_done_->load(); }

  // `cartpole run FILE --out OUT --set ...` (base overrides, then the run's), shell-quoted.
  std::string reproduce_command(const std::vector<std::string>& overrides, const std::string& out) const;
  const std::string& scenario_file() const { return scenario_file_; }
  PassCriterion criterion() const { return criterion_; }

 private:
  std::string scenario_file_;
  std::vector<std::string> base_overrides_;
  CompiledScenario base_;
  PassCriterion criterion_;
  const std::atomic<bool>* interrupt_;
  std::shared_ptr<std::atomic<long long>> runs_done_ = std::make_shared<std::atomic<long long>>(0);
};

}  // namespace cartpole
