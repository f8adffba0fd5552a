// A RunState on disk: what `cartpole run --save-state-at T FILE` writes and `--from-state FILE`
// reads. JSON, exact: every double as the shortest text that reads back to the same bits
// (non-finite ones as the strings "nan", "inf", "-inf"), the sensors' generators as the standard
// library writes them. The file names the run it was taken from and carries a SHA-256 of its
// content, so a damaged file, a file that is not a run state, or one of another format version is
// refused with the path and the first thing that is wrong, before any of it is used.
#pragma once

#include <string>

#include "cartpole/sim/run_state.h"

namespace cartpole {

// Where a saved state came from (recorded, shown, and checked for what must match a fork).
struct RunStateOrigin {
  std::string scenario;       // the scenario's name
  std::string scenario_file;  // as given to `cartpole run`
  std::string plant;          // "bullet (rk4)", "analytic (rk4)"
  std::string model;          // the model's name
  std::string model_sha256;   // of the model file's bytes
};

struct SavedRunState {
  RunState state;
  RunStateOrigin origin;
  std::string sha256;  // of the file's bytes (run.json records it)
};

inline constexpr int kRunStateFormatVersion = 1;

// The file's text for a state (deterministic: the same state gives the same bytes).
std::string run_state_file_text(const RunState& state, const RunStateOrigin& origin);

// Reads and verifies a state file. Throws cartpole::Error "<path>: <field>: expected ..., found
// ..." for anything that is not an intact run state of this format version.
SavedRunState read_run_state_file(const std::string& path);

}  // namespace cartpole
