// Regenerating a golden is explicit (`cartpole check RUN --golden FILE --update`, or `cartpole run
// ... --update-golden FILE`): the recorded expected values and the status are replaced by the
// run's, every tolerance and "why" is kept, entries marked "reference" keep their value, and the
// change is shown per metric (old -> new).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/check/golden.h"

namespace cartpole {

struct GoldenUpdate {
  std::string text;                // the new golden file
  std::vector<std::string> diff;   // "theta_rms: 0.01293 -> 0.012931 (+0.008 %)", unchanged ones too
  int changed = 0;
};

// Throws cartpole::Error naming the golden and key when the run lacks a metric, or when a value
// changes kind (number <-> null): a tolerance has to be written by hand then.
GoldenUpdate update_golden(const Golden& golden, const nlohmann::ordered_json& metrics_document,
                           const std::optional<std::string>& scenario_name);

// Reads RUN_DIR/metrics.json (and run.json), updates the golden file in place (atomically) and
// returns the update.
GoldenUpdate update_golden_file(const std::string& golden_path, const std::string& run_directory);

}  // namespace cartpole
