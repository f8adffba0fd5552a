// The JSON outputs of a run: metrics.json (status, end time, balance metrics, controller finals)
// and run.json (provenance: versions, revision, compiler, CPU, seed, timing).
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/metrics/balance_metrics.h"
#include "cartpole/core/run_result.h"

namespace cartpole {

nlohmann::ordered_json metrics_json(const RunResult& result, const BalanceMetrics& metrics);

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
