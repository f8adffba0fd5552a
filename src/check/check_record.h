// The result of a golden check kept in the run directory it checked (RUN_DIR/golden_check.json),
// written by `cartpole check` and `cartpole run --check`, read by `cartpole report RUN_DIR`:
// {"golden": FILE, "passed": bool, "failures": N, "rows": [{"name", "actual", "expected",
// "tolerance", "deviation", "pass", "message"}, ...]}.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/check/golden_check.h"

namespace cartpole {

inline constexpr const char* kGoldenCheckFile = "golden_check.json";

nlohmann::ordered_json check_report_json(const CheckReport& report);

// Writes report.run_directory/golden_check.json atomically. Throws cartpole::Error when it cannot.
void record_check_in_run_directory(const CheckReport& report);

// RUN_DIR/golden_check.json, or nullopt when the run has none. Throws cartpole::Error when it is
// not JSON.
std::optional<nlohmann::ordered_json> recorded_check(const std::string& run_directory);

}  // namespace cartpole
