// The JSON outputs of a run: metrics.json (status, end time, balance metrics, controller finals)
// and run.json (provenance: versions, revision, compiler, CPU, seed, timing).
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/metrics/balance_metrics.h"
#include "cartpole/core/tape.h"

namespace cartpole {

nlohmann::ordered_json metrics_json(const RunResult& result, const BalanceMetrics& metrics);

// The keys a metrics.json can hold, as a golden names them (src/check/golden.h): "t_end",
// each registered metric, "windows[i].<field>" with a field below, and "controller.<channel>"
// (the channels depend on the controller). Returns "" when `key` is one, else why not.
inline const std::vector<std::string>& window_metric_fields() {
  static const std::vector<std::string> fields = {"disturbance", "start", "end", "theta_peak_abs", "recovery_time"};
  return fields;
}
std::string why_not_a_metrics_key(const std::string& key);

struct Provenance {
  std::string scenario_name;
  std::string scenario_file;
  std::string plant;  // "bullet (rk4)", "analytic (rk4)"
  std::vector<std::pair<std::string, std::string>> engine;  // the engine's own provenance (version, precision)
  std::uint64_t seed = 0;
  double sim_time = 0.0;   // s simulated
  double wall_time = 0.0;  // s of wall-clock time the simulation took
};

nlohmann::ordered_json provenance_json(const Provenance& provenance);

// Text of a JSON document as written to disk (2-space indent, trailing newline); bytes that are
// not UTF-8 (from file paths) become U+FFFD.
std::string json_text(const nlohmann::ordered_json& document);

}  // namespace cartpole
