#include "src/margins/margin_runs.h"

#include "src/core/parallel_indices.h"
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/number_format.h"
#include "src/core/shell_words.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

std::string seconds(double t) { return format_audit_number(t) + " s"; }

// rad: a pole this still over the last quarter is at rest, whatever the first quarter did (a run
// that starts upright and is never disturbed).
constexpr double kAtRest = 1e-9;

}  // namespace

std::string to_string(PassCriterion criterion) {
  return criterion == PassCriterion::status ? "status" : "decaying";
}

PassCriterion pass_criterion_from_string(const std::string& text, const std::string& where) {
  if (text == "status") return PassCriterion::status;
  if (text == "decaying") return PassCriterion::decaying;
  throw Error(where + ": expected status or decaying, got '" + text + "'");
}

MarginRuns::MarginRuns(std::string scenario_file, std::vector<std::string> base_overrides, PassCriterion criterion,
                       const std::atomic<bool>* interrupt)
    : scenario_file_(std::move(scenario_file)),
      base_overrides_(std::move(base_overrides)),
      base_(compile_scenario(scenario_file_, base_overrides_)),
      criterion_(criterion),
      interrupt_(interrupt) {}

CompiledScenario MarginRuns::compile(const std::vector<std::string>& overrides) const {
  return overrides.empty() ? base_ : base_.with_overrides(overrides);
}

RunFacts MarginRuns::run(const std::vector<std::string>& overrides) const {
  const ScenarioRun run = run_scenario(compile(overrides), nullptr, {}, interrupt_);
  runs_done_->fetch_add(1);
  if (run.result.status == RunStatus::interrupted) {
    throw Interrupted("margins: interrupted during a run; summary.json and the report were not written");
  }
  RunFacts f;
  f.overrides = overrides;
  f.status = run.result.status;
  f.t_end = run.result.t_end;
  const Tape& tape = run.result.tape;
  const size_t rows = tape.rows();
  double first_quarter = 0.0, last_quarter = 0.0;
  size_t limiting = 0, friction = 0, sign_changes = 0;
  double last_sign = 0.0;
  for (size_t i = 0; i < rows; ++i) {
    const double theta = tape.true_state[i].theta;
    f.max_abs_theta = std::max(f.max_abs_theta, std::abs(theta));
    if (tape.t[i] <= 0.25 * f.t_end) first_quarter = std::max(first_quarter, std::abs(theta));
    if (tape.t[i] >= 0.75 * f.t_end) last_quarter = std::max(last_quarter, std::abs(theta));
    f.max_abs_force = std::max(f.max_abs_force, std::abs(tape.force_applied[i]));
    if (tape.actuator_limiting[i] != 0) ++limiting;
    const JointLoads& loads = tape.joint_loads[i];
    if (loads.cart_friction != 0.0 || loads.pole_friction != 0.0 || loads.cart_stuck || loads.pole_stuck) ++friction;
    const double sign = theta > 0.0 ? 1.0 : theta < 0.0 ? -1.0 : 0.0;
    if (sign != 0.0) {
      if (last_sign != 0.0 && sign != last_sign) ++sign_changes;
      last_sign = sign;
    }
  }
  if (rows > 0) {
    f.limiting_fraction = static_cast<double>(limiting) / static_cast<double>(rows);
    f.friction_fraction = static_cast<double>(friction) / static_cast<double>(rows);
  }
  if (f.t_end > 0.0) f.oscillation_hz = static_cast<double>(sign_changes) / (2.0 * f.t_end);
  if (f.status != RunStatus::completed) {
    f.passed = false;
    f.result = to_string(f.status) + " at " + seconds(f.t_end);
  } else if (criterion_ == PassCriterion::decaying && !(last_quarter < 0.5 * first_quarter) &&
             !(last_quarter <= kAtRest)) {
    f.passed = false;
    f.result = "completed, not decaying (max |theta| " + format_audit_number(first_quarter) + " in the first quarter, " +
               format_audit_number(last_quarter) + " rad in the last)";
  } else {
    f.passed = true;
    f.result = "completed";
  }
  return f;
}

std::vector<RunFacts> MarginRuns::run_all(const std::vector<std::vector<std::string>>& batch, int threads) const {
  std::vector<RunFacts> results(batch.size());
  for_each_index_in_parallel(batch.size(), threads, [&](size_t i) { results[i] = run(batch[i]); });
  return results;
}

std::string MarginRuns::reproduce_command(const std::vector<std::string>& overrides, const std::string& out) const {
  std::vector<std::string> words = {"cartpole", "run", scenario_file_, "--out", out};
  for (const std::vector<std::string>* list : {&base_overrides_, &overrides}) {
    for (const std::string& o : *list) {
      words.push_back("--set");
      words.push_back(o);
    }
  }
  return shell_command(words);
}

}  // namespace cartpole
