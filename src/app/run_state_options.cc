#include "src/app/run_state_options.h"

#include <cmath>
#include <cstdio>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/io/atomic_file.h"
#include "src/io/file_digest.h"
#include "src/app/argument_checks.h"

namespace cartpole {

void add_run_state_options(CLI::App& run, RunStateCommandLine& options) {
  run.add_option("--save-state-at", options.save_at,
                 "Save the run's whole state at time T (s, on a physics step) to FILE, to continue from it "
                 "later with --from-state (repeatable)")
      ->type_name("T FILE")
      ->type_size(2)
      ->allow_extra_args(false);
  run.add_option("--from-state", options.from_state,
                 "Continue from a state saved by --save-state-at instead of the scenario's initial state "
                 "(the scenario may change gains, noise or forces: a fork)")
      ->check(non_empty_path());
}

RunStatePlan::RunStatePlan(const RunStateCommandLine& options, const Scenario& scenario,
                           const std::string& run_directory) {
  const double dt = scenario.dt;
  const long long total_steps = std::llround(scenario.duration / dt);
  for (size_t i = 0; i + 1 < options.save_at.size(); i += 2) {
    const std::string& text = options.save_at[i];
    const std::string& file = options.save_at[i + 1];
    const std::string option = "--save-state-at " + text;
    double t = 0.0;
    try {
      size_t used = 0;
      t = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      throw Error(option + ": expected a time in seconds, got '" + text + "'");
    }
    if (!(t >= 0.0 && t <= scenario.duration)) {
      throw Error(option + ": expected a time from 0 to the run's duration, " + format_double(scenario.duration) +
                  " s, got " + text);
    }
    const double steps = t / dt;
    if (std::abs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps)) {
      throw Error(option + ": a state is saved at the start of a physics step (plant.dt " + format_double(dt) +
                  " s): use " + format_double(std::floor(steps) * dt) + " or " + format_double(std::ceil(steps) * dt));
    }
    if (file.empty()) throw Error(option + ": expected a file path, got ''");
    require_parent_directory(option, file);
    require_not_a_run_file(option, file, run_directory);
    for (const Save& other : saves_) {
      if (other.file == file) throw Error(option + ": " + file + " is already the file of another --save-state-at");
    }
    saves_.push_back(Save{std::min(std::llround(steps), total_steps), file});
  }
  origin_ = RunStateOrigin{scenario.name, scenario.file, scenario.plant->label(), scenario.model.name,
                           sha256_hex_of_file(scenario.model_path)};
  if (!options.from_state.empty()) {
    from_file_ = options.from_state;
    from_ = read_run_state_file(options.from_state);
    options_.from = &from_->state;
    for (const Save& save : saves_) {
      if (save.step < from_->state.step) {
        throw Error("--save-state-at " + format_double(static_cast<double>(save.step) * dt) + ": before t = " +
                    format_double(from_->state.time()) + " s, where the run continues from " + from_file_);
      }
    }
  }
  if (!saves_.empty()) {
    std::vector<long long> steps;
    for (const Save& save : saves_) steps.push_back(save.step);
    auto saves = saves_;
    auto written = written_;
    const RunStateOrigin origin = origin_;
    options_.capture = StateCapture{steps, [saves, written, origin](const RunState& state) {
      for (const Save& save : saves) {
        if (save.step != state.step) continue;
        const std::string text = run_state_file_text(state, origin);
        write_file_atomically(save.file, text);
        written->push_back(RunStateFileUse{save.file, sha256_hex(text), state.step, state.time(), ""});
      }
    }};
  }
}

void RunStatePlan::refuse(const std::string& why) const { throw Error(from_file_ + ": " + why); }

void RunStatePlan::finish(ScenarioRun& run) const {
  if (from_) {
    const RunStateOrigin& o = from_->origin;
    run.continued_from = RunStateFileUse{from_file_, from_->sha256, from_->state.step, from_->state.time(),
                                         "scenario '" + o.scenario + "' (" + o.scenario_file + "), " + o.plant +
                                             ", model '" + o.model + "' (SHA-256 " + o.model_sha256 + ")"};
  }
  run.saved_states = *written_;
  for (const Save& save : saves_) {
    bool saved = false;
    for (const RunStateFileUse& use : *written_) saved = saved || use.file == save.file;
    if (!saved) {
      std::fprintf(stderr, "--save-state-at %s %s: not saved: the run ended at t = %s s (%s) before it\n",
                   format_double(static_cast<double>(save.step) * run.scenario->dt).c_str(), save.file.c_str(),
                   format_double(run.result.t_end).c_str(), to_string(run.result.status).c_str());
    }
  }
}

}  // namespace cartpole
