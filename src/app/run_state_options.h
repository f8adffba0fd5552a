// `cartpole run --save-state-at T FILE` and `--from-state FILE`: the command line's side of run
// states (src/run/run_state_file.h). Checked before the run, so a typo costs nothing.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/run/run_state_file.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

namespace cartpole {

struct RunStateCommandLine {
  std::vector<std::string> save_at;  // --save-state-at T FILE (repeatable: pairs)
  std::string from_state;            // --from-state FILE
};

void add_run_state_options(CLI::App& run, RunStateCommandLine& options);

// The checked options for one run: what run_scenario needs, and what the run directory records.
class RunStatePlan {
 public:
  // Throws cartpole::Error naming the option: a time that is not a number, outside [0, duration]
  // or between two physics steps; a file whose directory does not exist or that would replace one
  // of the run directory's files; an unreadable, damaged or foreign --from-state file.
  RunStatePlan(const RunStateCommandLine& options, const Scenario& scenario, const std::string& run_directory);

  // For run_scenario; states are written (atomically) as the run reaches them.
  const RunStateOptions& options() const { return options_; }
  // After the run: records the files in `run` (run.json), and says on stderr which states a run
  // that ended early did not reach.
  void finish(ScenarioRun& run) const;
  // An error from continuing, with the --from-state file named.
  [[noreturn]] void refuse(const std::string& why) const;

 private:
  struct Save {
    long long step = 0;
    std::string file;
  };
  std::vector<Save> saves_;
  std::optional<SavedRunState> from_;
  std::string from_file_;
  RunStateOrigin origin_;
  RunStateOptions options_;
  std::shared_ptr<std::vector<RunStateFileUse>> written_ = std::make_shared<std::vector<RunStateFileUse>>();
};

}  // namespace cartpole
